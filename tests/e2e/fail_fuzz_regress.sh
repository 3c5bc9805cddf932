#!/bin/sh
# tests/e2e/fail_fuzz_regress.sh [DIR...] - every input that once crashed mgc (tests/fuzz/regress/,
# found by `make fuzz` or by hand; or the files of the DIRs: fail_fuzz_slow.sh gives it
# tests/fuzz/slow/, the inputs that once hung it) now gets diagnostics or compiles: mgc exits
# 0 or 1 within 30 s of CPU time (150 s under the sanitizers of `make asan`, which run mgc 3 to 5
# times slower), with no sanitizer report or internal error, and leaves no C file after errors;
# when it accepts the input, the C it writes compiles with -Wall -Wextra -Werror (issue 26: the
# scripts of tests/gen whose C did not compile are here too, language.md "Diagnostics": the
# generated C always compiles).
# The limit is CPU time (ulimit -t; SIGXCPU fails the input), so a loaded machine does not fail
# it; ten times that on the clock catches a hang that does not use the CPU.
set -u
. "$(dirname "$0")/lib/common.sh"
fail=0; n=0
limit=30
[ -n "${ASAN_OPTIONS:-}" ] && limit=150
[ $# -gt 0 ] || set -- "$top/tests/fuzz/regress"
for d in "$@"; do for f in "$d"/*; do
    [ -f "$f" ] || continue
    case "$f" in *.txt|*.md) continue;; esac
    n=$((n+1))
    b=$(basename "$f")
    rm -rf work && mkdir work && cp "$f" work/input.mg
    (cd work && ulimit -t $limit && exec timeout $((limit * 10)) "$mgc" --no-build input.mg) >out.txt 2>err.txt
    rc=$?
    why=""
    if [ $rc -ne 0 ] && [ $rc -ne 1 ]; then why="exit status $rc"
    elif grep -Eq 'Sanitizer|runtime error|internal error' err.txt; then why="sanitizer report or internal error"
    elif [ $rc -eq 1 ] && [ -n "$(cd work && ls -A | grep -v '^input\.mg$' | grep -Ev '\.(all|html)$')" ]; then
        why="files left after errors"
    elif [ $rc -eq 0 ] && [ -n "$(cd work && ls *.c 2>/dev/null)" ]; then
        for c in work/*.c; do
            ${CC:-cc} -O0 -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I"$top/runtime" -c -o work/x.o "$c" >>err.txt 2>&1 ||
                why="its C does not compile: $(grep -m1 'error' err.txt)"
        done
    fi
    if [ -n "$why" ]; then echo "FAIL $b: $why"; grep -E 'ERROR|SUMMARY|error' err.txt | head -5; fail=1
    else echo "ok   $b (exit $rc)"; fi
done; done
echo "fuzz regressions: $n inputs"
exit $fail
