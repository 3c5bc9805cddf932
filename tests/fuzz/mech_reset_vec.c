/* tests/fuzz/mech_reset_vec.c - mech/vec.c with a function that resets its file-scope state
 * (the cache of rotation matrices, which points into the arena and is not reset by
 * mech_init), for the in-process fuzzer (see fuzz_mgc.c). */
#include "../../mech/vec.c"

void fuzz_reset_mech(void);
void fuzz_reset_mech(void)
{
    mech = NULL;
    rcache = NULL;
    nrcache = caprcache = 0;
}
