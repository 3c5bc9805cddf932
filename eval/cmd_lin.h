/* eval/cmd_lin.h - linearization (language.md 7.9): Linearize, Linearize0, Linearize1,
 * GetTaylorSeries. */
#ifndef MGC_EVAL_CMD_LIN_H
#define MGC_EVAL_CMD_LIN_H

#include "cmd.h"

CmdFn cmd_linearize;

#endif
