/* codegen/codegen.h - the model as a C program that drives libmgrt. */
#ifndef MGC_CODEGEN_H
#define MGC_CODEGEN_H

#include <stdio.h>

#include "model.h"

/* Write the C program for m to f.  Deterministic: the same model gives the
 * same bytes. */
void cg_emit(FILE *f, const Model *m, int no_main);
/* NAME.h: the C interface of a NAME.c written with no_main (mgc --no-main) */
void cg_emit_header(FILE *f, const Model *m);

#endif
