/* eval/cmd_force.h - forces and torques (language.md 5). */
#ifndef MGC_EVAL_CMD_FORCE_H
#define MGC_EVAL_CMD_FORCE_H

#include "cmd.h"

CmdFn cmd_add_force, cmd_spring_damper, cmd_gravity, cmd_add_torque, cmd_torque_damper;

#endif
