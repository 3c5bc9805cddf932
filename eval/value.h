/* eval/value.h - values of expressions: scalars, vectors, dyadics, matrices, arrays, frames,
 * points and sets of objects; kinematic names; the responses of the transcript.  Calls of
 * commands go through ev->calls (cmd_table.c). */
#ifndef MGC_EVAL_VALUE_H
#define MGC_EVAL_VALUE_H

#include "eval_int.h"

Val *ev_value(Eval *ev, Ast *a, LowerCtx *lc);
Val *ev_object_value(Eval *ev, Ast *a, LowerCtx *lc);   /* an expression where an object is meant (0.2) */
/* one index of a selection from n rows or columns: i, lo:hi or ':' (0.9), 1-based in *lo..*hi
 * (not checked against n); 1 for a single index, 2 for a range, 0 after an error */
int  ev_index_range(Eval *ev, Ast *a, int n, int *lo, int *hi, LowerCtx *lc);
/* m[idx...] of a matrix or an array, at's location for the messages: an element for single
 * indices, a block for ranges (an array's a[2:4] is an array) */
Val *ev_select(Eval *ev, Val *m, Ast *at, Ast **idx, int nidx, LowerCtx *lc);
Val *val_scalar(Ex *s);
Val *val_vector(Vec *v);
const char *val_kind_name(VKind k);
char *val_text(Val *v);
void val_to_zline(ZpLine *l, Val *v);       /* val_text as the pieces of a response (11.1) */
void ev_respond(Eval *ev, const char *name, Val *v);
void ev_respond_expr(Eval *ev, const char *text, Val *v);   /* Echo, a lone expression */

#endif
