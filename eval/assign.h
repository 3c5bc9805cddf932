/* eval/assign.h - the assignments (language.md 0.7). */
#ifndef MGC_EVAL_ASSIGN_H
#define MGC_EVAL_ASSIGN_H

#include "cmd.h"

void ev_assign(Eval *ev, Stmt *s);

#endif
