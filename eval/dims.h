/* eval/dims.h - dimensional consistency (language.md 9.6): the checks are recorded where the
 * values are formed and made after the whole file (dims_check); units as factors (ev_unit). */
#ifndef MGC_EVAL_DIMS_H
#define MGC_EVAL_DIMS_H

#include "eval_int.h"

/* m: --units; unchecked: the script gives no units (language.md 9.6), so nothing is reported
 * but one note at the first place a check would have reported */
void dims_reset(UnitsMode m, int unchecked);
/* a dimension mismatch found outside dims_check (two sources of one quantity), reported as
 * dims_check reports its own: an error, a warning with --units=warn, or nothing with off */
void dims_report(Loc loc, const char *fmt, ...) MG_PRINTF(2, 3);
void dims_sum(Ast *node, int n, Ast **terms, Val **vals);   /* a chain of + and -, all its terms */
void dims_def(Loc loc, Ent *e, int k, Val *v);
void dims_eq(Loc loc, Val *l, Val *r);
void dims_kind(Loc loc, Val *v, UDim want, const char *what);
void dims_unit(Loc loc, Val *v, UDim want, const char *unit, const char *name);
void dims_angle(Loc loc, Val *v, const char *text);
void dims_same(Loc loc, const char *fn, Val *a, const char *ta, Val *b, const char *tb);
void dims_pow(Loc loc, Val *base, Val *exp, const char *text);
void dims_expect(Loc loc, Val *v, const UDim *got, UDim want, const char *who, const char *desc, const char *arg);
void dims_check(Eval *ev);
UDim dims_of(int mass, int length, int time);
const char *dims_header(Val *v);
int dims_reported(void);
/* an AST unit as a factor and a dimension; 0 after the error */
int ev_unit(Eval *ev, AstUnit *u, UnitValue *out);

#endif
