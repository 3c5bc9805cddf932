/* eval/cmd_stmt.h - the statement keywords of quantities, Echo, the names mgc ignores, and
 * Expand( name ) as a statement. */
#ifndef MGC_EVAL_CMD_STMT_H
#define MGC_EVAL_CMD_STMT_H

#include "cmd.h"

CmdStmtFn stmt_constants, stmt_variables, stmt_specified, stmt_inputs, stmt_outputs, stmt_output_plots, stmt_unit_system,
    stmt_unit_system_call, stmt_objects, stmt_echo, stmt_ignored, stmt_setting, stmt_code,
    stmt_set_digits;
/* Expand( name ), Factor( name, ... ) (CMD_REDEFINES): the result replaces the name's
 * definition (language.md 7.9); 1 if it did */
int stmt_redefine(Eval *ev, Ast *a);

#endif
