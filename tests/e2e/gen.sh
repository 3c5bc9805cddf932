#!/bin/sh
# tier: slow
# tests/e2e/gen.sh - a fixed part of the script generator's run (issue 26, tests/gen/run.sh):
# 60 scripts of seed 26 (mode mix: 60% valid models, 40% with one thing broken) through mgc,
# the C compiler and the programs, with every property of run.sh (no signal, no hang, memory
# below its budget, every error a FILE:LINE:COL diagnostic in the file, every accepted
# script's C compiling without a warning, every program running 0.1 s or stopping with a
# message).  About 20 s of CPU; `make gen N=100000` is the long run.  The generator is built
# here from tests/gen/mggen.c, so that the test never runs a stale one.
set -u
. "$(dirname "$0")/lib/common.sh"
[ -f "$top/build/libmgrt.a" ] || { echo "libmgrt is not built"; exit 77; }
${CC:-cc} -O2 -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -o mggen "$top/tests/gen/mggen.c" || { echo "FAIL mggen does not build"; exit 1; }
GEN_BIN=$(pwd)/mggen GEN_SEED=26 GEN_MODE=mix GEN_KEEP=$(pwd)/gen-failed sh "$top/tests/gen/run.sh" 60 >gen.txt 2>&1
rc=$?
cat gen.txt
check "the generator's 60 scripts: none failed (exit $rc)" [ $rc -eq 0 ]
# the run must exercise what it checks: scripts accepted, built and run, and scripts rejected
acc=$(sed -n 's/^gen: .* in [0-9]* s: \([0-9]*\) accepted.*/\1/p' gen.txt)
rej=$(sed -n 's/^gen: .*, \([0-9]*\) rejected with diagnostics.*/\1/p' gen.txt)
ran=$(sed -n 's/^gen: .* C files built, \([0-9]*\) runs to tFinal.*/\1/p' gen.txt)
check "some accepted (${acc:-?}), some rejected (${rej:-?}), some run to tFinal (${ran:-?})" \
    [ "${acc:-0}" -ge 20 -a "${rej:-0}" -ge 10 -a "${ran:-0}" -ge 15 ]
exit $fail
