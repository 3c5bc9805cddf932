/* eval/check.h - mgc --check: every motion the script defines, compared at random states with
 * the accelerations of Kane's, Gibbs-Appell's and Lagrange's methods derived again. */
#ifndef MGC_EVAL_CHECK_H
#define MGC_EVAL_CHECK_H

#include "eval_int.h"

void ev_check_solve(Eval *ev, Ast *eqs, Ex **eqx, Sym **x, Ex **sol, int n);
void ev_check_system(Eval *ev, Ast *eqs, Sym **x, Ex **A, Ex **b, int n);
/* the recursive form (unknowns rx) against the dense A x = b of the same equations */
void ev_check_recursive(Eval *ev, const MRec *r, Sym **rx, int nr, Sym **x, Ex **A, Ex **b, int n);
void ev_check_finish(Eval *ev);

/* every Solve and SolveDt at the Input state of model m and at states near it that satisfy its
 * SolveSetInput equations (after the model is built) */
void ev_check_input(Eval *ev, const Model *m);

#endif
