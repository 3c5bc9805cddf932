/* codegen/emit_c_rec.h - the recursive form of ODE(Kane, u1', ...) (Model.rec, the steps of
 * the articulated-body algorithm) as C in several functions, for emit_c.c's emitter (its
 * rec_split).  Above 2 * REC_PART steps, segments of steps that print the same share one
 * function model_segK(mg_v, in, out) that each body calls with a table of where its inputs
 * are; when they are mostly unalike, or an assigned name is read, the steps go to functions
 * model_solve_partK of REC_PART steps each. */
#ifndef MGC_EMIT_C_REC_H
#define MGC_EMIT_C_REC_H

#include "walk.h"

enum { REC_PART = 400 };        /* steps of one model_solve_partK */

/* Write the functions of w->m->rec and model_solve (prefix P: "model", "run1", ...) through
 * w's emitter (its fn_begin, fn_end and pivot); 0: the form is small enough for one function,
 * or its assigned names keep it in one, and nothing was written. */
int emit_c_rec(Walk *w, const char *P);

#endif
