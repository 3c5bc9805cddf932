/* eval/cmd_get.h - the getters of frames, points and sets (language.md 3.2, 4.1, 5.1, 7.1, 7.8). */
#ifndef MGC_EVAL_CMD_GET_H
#define MGC_EVAL_CMD_GET_H

#include "cmd.h"

CmdFn cmd_set_getter, cmd_frame_getter, cmd_rotation_matrix, cmd_partial_angular, cmd_point_position, cmd_point_velocity,
    cmd_partial_velocity, cmd_spring_potential;

#endif
