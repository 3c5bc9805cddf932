/* tests/fuzz/sym_reset_num.c - sym/num.c with a function that resets its file-scope
 * state, and fuzz_reset_sym() over sym/ and mech/, for the in-process fuzzer (see fuzz_mgc.c). */
#include "../../sym/num.c"

void fuzz_reset_expr(void);
void fuzz_reset_diff(void);
void fuzz_reset_mech(void);
void fuzz_reset_sym(void);

/* every module's file-scope state that points into the arena or counts across runs */
void fuzz_reset_sym(void)
{
    fuzz_reset_expr();
    fuzz_reset_diff();
    fuzz_reset_mech();
    overflow = 0;
}
