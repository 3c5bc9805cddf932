/* eval/cmd_matrix.h - the matrix functions of language.md 0.9 (cmd_matrix.c) */
#ifndef MGC_EVAL_CMD_MATRIX_H
#define MGC_EVAL_CMD_MATRIX_H

#include "cmd.h"

CmdFn cmd_transpose, cmd_det_trace, cmd_inverse, cmd_element, cmd_rows_cols, cmd_identity_zero, cmd_diagonal,
    cmd_eigen;

#endif
