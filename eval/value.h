/* eval/value.h - values of expressions: scalars, vectors, dyadics, matrices, arrays, frames,
 * points and sets of objects; kinematic names; the responses of the transcript.  Calls of
 * commands go through ev->calls (cmd_table.c). */
#ifndef MGC_EVAL_VALUE_H
#define MGC_EVAL_VALUE_H

#include "eval_int.h"

Val *ev_value(Eval *ev, Ast *a, LowerCtx *lc);
Val *ev_object_value(Eval *ev, Ast *a, LowerCtx *lc);   /* an expression where an object is meant (0.2) */
Val *val_scalar(Ex *s);
Val *val_vector(Vec *v);
const char *val_kind_name(VKind k);
char *val_text(Val *v);
void val_to_zline(ZpLine *l, Val *v);       /* val_text as the pieces of a response (11.1) */
void ev_respond(Eval *ev, const char *name, Val *v);
void ev_respond_expr(Eval *ev, const char *text, Val *v);   /* Echo, a lone expression */

#endif
