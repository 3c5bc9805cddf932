#!/bin/sh
# tier: slow
# tests/e2e/fail_fuzz_slow.sh - the inputs of tests/fuzz/slow/, which once hung mgc (one takes
# 10 s of CPU today), replayed as fail_fuzz_regress.sh replays tests/fuzz/regress/: exit 0 or 1
# within its CPU limit, no sanitizer report or internal error, no C file left after errors.
exec sh "$(dirname "$0")/fail_fuzz_regress.sh" "${MGC_TOP:-$(cd "$(dirname "$0")/../.." && pwd)}/tests/fuzz/slow"
