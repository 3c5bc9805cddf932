/* eval/ctval.h - values at compile time (language.md 7.7, "Values at compile time"): the one rule
 * of EvaluateToNumber and EvaluateAtInput outside Input items, Input( x ), the numeric Solve and
 * every command that needs numbers when mgc runs -- the Constant values and the Input values
 * given so far, in SI units, with the initial values of the states; and the warning when such a
 * number reaches the generated program. */
#ifndef MGC_EVAL_CTVAL_H
#define MGC_EVAL_CTVAL_H

#include "eval_int.h"

/* one evaluation: the values as they stand (the Input items given so far, or the first
 * ev->ct_before of them when ev->ct_limited), with the values ct_set gives taking the place
 * of those names' own */
typedef struct CtEnv CtEnv;
CtEnv *ct_begin(Eval *ev);
void ct_set(CtEnv *c, Sym *s, double v);
/* 1 and the value of e (ct_expand'ed), or 0: ct_missing names the first symbol without a value */
int ct_eval(CtEnv *c, Ex *e, double *out);
int ct_eval_expanded(CtEnv *c, Ex *e, double *out);    /* e already ct_expand'ed */
const char *ct_missing(const CtEnv *c);
/* the end of the evaluation: the constants and states whose values it used join ev->ct_srcs
 * (with log), for the warning of 7.7 */
void ct_end(CtEnv *c, int log);

/* e with every definition applied and every assigned name expanded, repeatedly */
Ex *ct_expand(Eval *ev, Ex *e);
/* the value of e at compile time; 0 and the name without a value in *missing */
int ct_number(Eval *ev, Ex *e, double *out, const char **missing);

/* The listed values of EvaluateAtInput( expr, x = v [unit], ... ) and EvaluateToNumber (the
 * arguments from first on): e with each listed name replaced by its value, before and after
 * its definitions are applied.  NULL after the error. */
Ex *ct_listed(Eval *ev, Ast *call, int first, Ex *e, LowerCtx *lc);

/* The warning of 7.7 for a definition made from values at compile time (e->ct), once per
 * name, where what the program computes reaches it: name, printed as given. */
void ct_warn(Eval *ev, Ent *e, const char *name);
/* the same for the sources in srcs (Sym*), at loc */
void ct_warn_srcs(Eval *ev, const PtrVec *srcs, const char *name, Loc loc);

#endif
