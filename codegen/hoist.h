/* codegen/hoist.h - products and sums of constants, computed once per run.
 *
 * Mass matrices and forcing terms repeat products of constants (20*m*L^2, G*mE) in
 * every entry; in C each costs its multiplications at every right-hand side.  A Hoist
 * rewrites expressions so that each maximal constant part of a product (with the
 * product's number), each sum of constants, and each function of constants becomes a
 * parameter: a new SYM_CONST symbol mg_kN whose value model_derive computes once, after
 * --set, from the constants.  The rewritten expressions are equal to the originals;
 * with the same inputs the same parameters come out, in order of first use
 * (deterministic). */
#ifndef MGC_HOIST_H
#define MGC_HOIST_H

#include "expr.h"

typedef struct Hoist Hoist;

Hoist *hoist_new(void);
/* a constant that is not known when model_derive runs (an Input computed at start by
 * EvaluateToNumber, after the derived constants): not part of any parameter */
void   hoist_exclude(Hoist *h, Sym *s);
void   hoist_exclude_all(Hoist *h);         /* hoist() changes nothing */
void   hoist_free(Hoist *h);
Ex    *hoist(Hoist *h, Ex *e);          /* e with its constant parts replaced by parameters */
int    hoist_count(const Hoist *h);
/* multiplications and additions the parameters save per evaluation of everything hoisted
 * so far (each rewritten node counted once) */
long   hoist_saved(const Hoist *h);
Sym   *hoist_sym(const Hoist *h, int k);   /* the parameter mg_k<k+1> */
Ex    *hoist_value(const Hoist *h, int k); /* what it stands for (constants only) */

#endif
