/* eval/ode.h - the ODE statement: the Model of a run (Input and Output lists resolved, the state
 * vector ordered, every value SI) and the program of several runs. */
#ifndef MGC_EVAL_ODE_H
#define MGC_EVAL_ODE_H

#include "eval_int.h"

Model *ev_build_model(Eval *ev, Stmt *ode, const char *name);
int ev_program_target(Eval *ev, ModelRuns *p, Stmt **stmts);
/* 1 if the ODE statement s, right after the ODE statement prev, is the same run in another
 * target (`ODE() bmi` then `ODE() bmi.m`, 10.3): one stem without a directory, two targets */
int ev_ode_twin(const Eval *ev, const Stmt *prev, const Stmt *s);
void ev_model_dims(Eval *ev, Model *m);     /* the SI dimensions of its constants and states, again */
void ev_input_dims(Eval *ev);               /* without an ODE statement: the Input units give dimensions */

#endif
