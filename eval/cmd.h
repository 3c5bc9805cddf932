/* eval/cmd.h - what a command's handler needs: the types of the handlers, and the helpers
 * that the command families share (cmd.c): the arguments of a command read by kind with the
 * messages of language.md, the failure of mech/, the responses.  Includes the layers below
 * (symtab, lower, value, dims, transcript, solve) so that a handler's file includes this and
 * its own header.  The handlers are bound to the rows of base/command_list.h in cmd_table.c
 * (docs/design.md, "The command table"). */
#ifndef MGC_EVAL_CMD_H
#define MGC_EVAL_CMD_H

#include "eval_int.h"
#include "dims.h"
#include "lower.h"
#include "solve.h"
#include "symtab.h"
#include "transcript.h"
#include "value.h"

/* the handlers of the rows, by kind (c is the row) */
/* METHOD and FUNCTION: r is the receiver (NULL for a FUNCTION); NULL for a statement or an error */
typedef Val *CmdFn(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc);
/* SCALAR and MATH_AS: args[0..n-1] are the lowered arguments (NULL with CMD_RAW_ARGS) */
typedef Ex *CmdScalarFn(Eval *ev, Ast *call, Ex **args, int n, const Cmd *c, LowerCtx *lc);
/* KEYWORD (call NULL), STATEMENT and SETTING (call the call, or the bare name) */
typedef void CmdStmtFn(Eval *ev, Stmt *s, Ast *call, const Cmd *c);

/* the RV_* bit of a receiver's value, or 0 when it is no object */
unsigned cmd_receiver_class(const Val *r);

int cmd_ensure_mech(Eval *ev);
Val *cmd_fail(Loc loc, LowerCtx *lc);           /* mech->err at loc */
int cmd_need_N(Loc loc, LowerCtx *lc);
int cmd_has_word(const char *s, const char *w);
const char *cmd_object_desc(Val *v);
const char *cmd_val_name(Val *v, Ast *a);
Val *cmd_arg(Eval *ev, Ast *a, LowerCtx *lc);
Val *cmd_arg_of(Eval *ev, Ast *a, VKind want, const char *cmd, LowerCtx *lc);
Ex  *cmd_unit_arg(Eval *ev, Ast *a, UDim want, const char *cmd, const char *desc, LowerCtx *lc);
Vec *cmd_arg_vec(Eval *ev, Ast *a, const char *cmd, LowerCtx *lc);
Ex *cmd_arg_scalar(Eval *ev, Ast *a, const char *cmd, LowerCtx *lc);
Frame *cmd_arg_frame(Eval *ev, Ast *a, LowerCtx *lc);
Point *cmd_arg_point(Eval *ev, Ast *a, LowerCtx *lc);
int cmd_nargs(Ast *call, int lo, int hi, const char *usage, LowerCtx *lc);
int cmd_arity_error(const char *name, int want, int got, Loc loc);     /* "NAME expects N arguments, got M"; 0 */
void cmd_respond_vec(Eval *ev, const char *name, Vec *v);
void cmd_respond_ex(Eval *ev, const char *name, Ex *e);
Val *cmd_array_of(int n, Ex **x);
Ex *cmd_explicit_cb(Ex *e, void *ctx);
/* the set of a getter's receiver (a particle or body is a set of one); what: what a massless
 * member has none of (7.8's message), or NULL */
ObjSet *cmd_as_set(Val *r, Ast *recv, const char *what, LowerCtx *lc);

#endif
