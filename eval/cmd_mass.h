/* eval/cmd_mass.h - mass and inertia (language.md 2). */
#ifndef MGC_EVAL_CMD_MASS_H
#define MGC_EVAL_CMD_MASS_H

#include "cmd.h"

CmdFn cmd_set_mass, cmd_set_inertia;

#endif
