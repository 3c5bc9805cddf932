/* eval/cmd_decl.h - declarations of frames, points, particles and bodies (language.md 1), and
 * assignments to kinematic, force, vector and dyadic names. */
#ifndef MGC_EVAL_CMD_DECL_H
#define MGC_EVAL_CMD_DECL_H

#include "cmd.h"

Ent *ev_declare_mech(Eval *ev, Keyword kw, AstItem *it);
int  ev_assign_mech(Eval *ev, Stmt *s, Ast *lhs, int *handled);

#endif
