/* eval/cmd_fn.h - the functions of vectors and the symbolic commands (language.md 7.5-7.9), the
 * math functions written with others (8: sinDegrees, ...). */
#ifndef MGC_EVAL_CMD_FN_H
#define MGC_EVAL_CMD_FN_H

#include "cmd.h"

CmdFn cmd_each, cmd_system, cmd_dot_cross, cmd_express, cmd_magnitude, cmd_angle_between, cmd_dt_vec, cmd_d_vec, cmd_explicit_val,
    cmd_dtdt, cmd_coefficient;
CmdScalarFn cmd_evaluate, cmd_sqrt, cmd_dt, cmd_d, cmd_explicit, cmd_expand, cmd_factor, cmd_to_number, cmd_input_value, cmd_degrees_in,
    cmd_degrees_out;

#endif
