/* eval/cmd_animate.h - Animate( A, O {, X} ). */
#ifndef MGC_EVAL_CMD_ANIMATE_H
#define MGC_EVAL_CMD_ANIMATE_H

#include "cmd.h"

CmdStmtFn stmt_animate;

#endif
