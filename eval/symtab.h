/* eval/symtab.h - the symbol table: entities by name in two namespaces (language.md 0.2), the
 * predefined and reserved names, the symbols of derivatives, and the writer of definitions. */
#ifndef MGC_EVAL_SYMTAB_H
#define MGC_EVAL_SYMTAB_H

#include "eval_int.h"

int  ev_predefined(const char *name);                           /* PRE_*: System, Newtonian, t, pi (0.10) */
int  ev_is_object_kind(EntKind k);
Ent *ev_lookup_in(Eval *ev, const char *name, int objects);    /* in one namespace (0.2) */
Ent *ev_lookup(Eval *ev, const char *name);                     /* a quantity, else an object */
Ent *ev_lookup_obj(Eval *ev, const char *name);                 /* an object, else a quantity */
int  ev_reserved_in(Eval *ev, const char *name, Loc loc, int objects);
Ent *ev_declare(Eval *ev, const char *name, Loc loc, EntKind kind);
int  ev_reserved(Eval *ev, const char *name, Loc loc);
/* a name that a failed statement would have defined: later uses are not reported */
void ev_mark_failed(Eval *ev, const char *name, Loc loc);
Sym *ev_deriv_sym(Ent *e, int k);                               /* the symbol of e^(k), made on demand */
Sym *ev_deriv_hook(Sym *s);                                     /* the next derivative (sym's Dt hook) */
const char *ev_marks_name(Ent *e, int k);                       /* "x''" */
int  ev_sign_ok(const Ent *e, double x);    /* x suits the sign restriction of constant e (1.3) */

#endif
