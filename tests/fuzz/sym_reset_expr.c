/* tests/fuzz/sym_reset_expr.c - sym/expr.c with a function that resets its file-scope
 * state, for the in-process fuzzer (see fuzz_mgc.c). */
#include "../../sym/expr.c"

void fuzz_reset_expr(void);
void fuzz_reset_expr(void)
{
    ex_zero = ex_one = NULL;
    table = NULL;
    table_cap = table_n = 0;
    next_id = 1;
    next_sym_id = 1;
    the_t = the_pi = NULL;
    divzero = 0;
}
