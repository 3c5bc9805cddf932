#!/bin/sh
# tier: slow
# tests/e2e/mutants_cc.sh - the mutation test of accepted scripts through the C compiler (issue
# 26): tests/e2e/mutants.sh with MUTANTS_OF=accepted (the seeds of the fuzz corpus that mgc
# accepts, about 120) and MUTANTS_CC=1, 300 mutants of seed 26: besides mutants.sh's checks (no
# signal, no hang, every exit 1 a FILE:LINE:COL diagnostic), the C of every mutant that mgc
# accepts compiles and links with -Wall -Wextra -Werror (language.md, "Diagnostics": the C of
# an accepted script always compiles).  About 30 s of CPU; `make mutants N=20000
# MUTANTS_OF=accepted MUTANTS_CC=1` is a long run.
[ -f "${MGC_TOP:-$(cd "$(dirname "$0")/../.." && pwd)}/build/libmgrt.a" ] || { echo "libmgrt is not built"; exit 77; }
MUTANTS_OF=accepted MUTANTS_CC=1 MUTANT_SEED=${MUTANT_SEED:-26} MUTANTS=${MUTANTS:-300} \
    exec sh "$(dirname "$0")/mutants.sh"
