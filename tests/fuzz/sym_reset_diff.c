/* tests/fuzz/sym_reset_diff.c - sym/diff.c with a function that resets its file-scope
 * state, for the in-process fuzzer (see fuzz_mgc.c). */
#include "../../sym/diff.c"

void fuzz_reset_diff(void);
void fuzz_reset_diff(void)
{
    free(memo);                 /* diff.c owns its memo (malloc'ed, not in the arena) */
    memo = NULL;
    memo_cap = memo_n = 0;
    generation = 1;
    deriv_hook = NULL;
    zero_sym = NULL;
    ex_subst_defs_free();       /* ex_subst_defs's memo: node ids restart with every input */
    defs_gen = 0;
}
