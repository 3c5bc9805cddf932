/* eval/cmd_table.h - the handlers bound to the rows of the command table, and the dispatch of
 * statements and calls. */
#ifndef MGC_EVAL_CMD_TABLE_H
#define MGC_EVAL_CMD_TABLE_H

#include "cmd.h"

/* the calls of commands, for ev->calls */
extern const EvCalls cmd_table_calls;
/* a keyword statement: its KEYWORD row's handler */
void cmd_keyword_stmt(Eval *ev, Stmt *s);
/* a lone expression that is a command written as a statement, a name mgc ignores or
 * Expand( name ): run it, 1; else 0 */
int cmd_statement(Eval *ev, Stmt *s);
/* X.Name( args ) (stmt: written as a statement) */
Val *ev_method(Eval *ev, Ast *a, LowerCtx *lc, int stmt);
/* Name( args ) of a FUNCTION row (*handled 0: none, the scalar forms apply) */
Val *ev_mech_call(Eval *ev, Ast *a, LowerCtx *lc, int stmt, int *handled);

#endif
