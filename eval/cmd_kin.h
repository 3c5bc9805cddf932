/* eval/cmd_kin.h - kinematics (language.md 3, 4): rotations, SetRotationMatrixODE, Translate,
 * SetPosition, Set*Velocity/Acceleration of points and frames. */
#ifndef MGC_EVAL_CMD_KIN_H
#define MGC_EVAL_CMD_KIN_H

#include "cmd.h"

CmdFn cmd_rotate, cmd_rotation_ode, cmd_translate, cmd_set_velocity, cmd_angular;
/* form the velocities Translate deferred, before a kinematic definition changes */
void cmd_kin_freeze(void);
/* w_B_A> (vel), alf_B_A> (acc) or both of b in a (3.2's re-set rule, 3.5's assignments) */
int cmd_set_angular(Eval *ev, Frame *b, Frame *a, Vec *w, int vel, int acc, Loc at, Loc loc, const char *redefined,
                    LowerCtx *lc);

#endif
