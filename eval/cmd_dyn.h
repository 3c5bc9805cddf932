/* eval/cmd_dyn.h - dynamics (language.md 1.6, 7.2, 7.3): generalized speeds and coordinates,
 * GetDynamicsKane, GetDynamicsLagrange, GetGeneralizedForce, GetGeneralizedEffectiveForce,
 * GetStaticsKane, GetStaticsLagrange. */
#ifndef MGC_EVAL_CMD_DYN_H
#define MGC_EVAL_CMD_DYN_H

#include "cmd.h"

CmdFn cmd_kane, cmd_lagrange, cmd_gen_speeds, cmd_gen_coords, cmd_generalized, cmd_statics_lagrange;
/* the independent generalized speeds as they stand (1.6) */
PtrVec cmd_independent_speeds(Eval *ev);

#endif
