/* parser/dialect.h - the dialect of a script by its content (language.md 12). */
#ifndef MGC_DIALECT_H
#define MGC_DIALECT_H

#include <stddef.h>

#include "diag.h"

/* 1 if the first statement of src that only one dialect has is an Autolev 4.1 one (an AUTOLEV
 * row of base/command_list.h: `FRAMES A, B`, `SIMPROT(N, A, 3, q)`, `Zero = FR() + FRSTAR()`),
 * with *at its word; 0 if it is a MotionGenesis one (NewtonianFrame, RigidFrame, RigidBody, an
 * `X.Cmd(` call) or there is none: the script is read as MotionGenesis. */
int dialect_autolev(const char *src, size_t len, Loc *at);

#endif
