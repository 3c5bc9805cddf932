/* eval/cmd_solve.h - Solve, SolveDt, Constrain and SolveSetInput. */
#ifndef MGC_EVAL_CMD_SOLVE_H
#define MGC_EVAL_CMD_SOLVE_H

#include "cmd.h"

CmdStmtFn stmt_solve, stmt_constrain, stmt_setinput, stmt_setdt;
CmdFn cmd_solve_value;

#endif
