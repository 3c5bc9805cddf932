/* codegen/codegen.h - the model as a program: C that drives libmgrt (emit_c.c), and
 * the targets of language.md 10.6.  Each target is an emitter of the one walk of
 * the Model (walk.h). */
#ifndef MGC_CODEGEN_H
#define MGC_CODEGEN_H

#include <stdio.h>

#include "model.h"

/* Write the C program for m to f.  Deterministic: the same model gives the
 * same bytes.  split_nodes: a coefficient matrix of ODE(eqs, unknowns) whose
 * expressions have more distinct nodes than this is assembled by several
 * functions (CG_SPLIT_DEFAULT; 0: never). */
enum { CG_SPLIT_DEFAULT = 3000 };
void cg_emit(FILE *f, const Model *m, int no_main, int split_nodes);
/* A program of several ODE statements (language.md 10.3): one C file that performs every run */
void cg_emit_runs(FILE *f, const ModelRuns *p, int split_nodes);
/* NAME.h: the C interface of a NAME.c written with no_main (mgc --no-main) */
void cg_emit_header(FILE *f, const Model *m);

/* NAME.py, NAME.m (language.md 10.6); no_main and split_nodes are C's */
void cg_emit_py(FILE *f, const Model *m, int no_main, int split_nodes);
void cg_emit_m(FILE *f, const Model *m, int no_main, int split_nodes);

/* the program for m in its target language (m->target), and the file extension */
typedef void (*CgEmitFn)(FILE *f, const Model *m, int no_main, int split_nodes);
extern const CgEmitFn cg_emitters[LANG_COUNT];
extern const char *const cg_ext[LANG_COUNT];

/* a program of several runs (language.md 10.3) in each target language (p->target) */
void cg_emit_py_runs(FILE *f, const ModelRuns *p, int split_nodes);
void cg_emit_m_runs(FILE *f, const ModelRuns *p, int split_nodes);
typedef void (*CgEmitRunsFn)(FILE *f, const ModelRuns *p, int split_nodes);
extern const CgEmitRunsFn cg_emit_runs_fns[LANG_COUNT];

#endif
