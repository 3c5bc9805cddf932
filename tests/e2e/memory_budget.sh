#!/bin/sh
# tests/e2e/memory_budget.sh - mgc's memory budget (language.md 0.12 "Memory", issue 25): a
# statement that would take mgc past MGC_MEMORY_LIMIT fails at its line with `expression too
# large: the statement would need more than N MB (the budget is L MB)`, exit 1, no C file,
# and mgc's resident size (GNU time's maximum, when /usr/bin/time is there) stays below the
# budget; a small model under the same budget builds its C; a budget that is not a number of
# MB is a usage error (exit 2).  The script multiplies out the 16th power of a sum of nine
# terms (735,471 terms: 950 MB and 10 s without a budget), cut short at 40 MB (300 MB under
# make asan) in about 0.5 s of CPU.
set -u
. "$(dirname "$0")/lib/common.sh"
# written by echo, not a here-document: tests/fuzz/corpus.sh would make it a seed of the
# mutation test, whose mutants would take 10 s and 1 GB each without this small budget
{
    echo "Constant a, b, c, d, e, f, g, h"
    echo "c0 = 2 + 3"
    echo "y = Expand((a + b + c + d + e + f + g + h + 1)^16)"
    echo "Variable q'"
    echo "q' = -q + a"
    echo "Input a = 1, q = 1, tFinal = 1"
    echo "ODE() big"
} > big.mg
# under the sanitizers of make asan, mgc's resident size is several times larger
L=40
[ -n "${ASAN_OPTIONS:-}" ] && L=300
# the resident size is checked without the sanitizers only: under make asan it holds ASan's shadow
# memory and its quarantine of freed blocks, which mgc neither allocates nor can count (317 MB seen
# against a budget of 300 MB, while mgc stopped at the line as it should)
timer=
[ -x /usr/bin/time ] && [ -z "${ASAN_OPTIONS:-}" ] && timer="/usr/bin/time -f %M -o rss.txt"
MGC_MEMORY_LIMIT=$L $timer "$mgc" --echo --no-build big.mg >out.txt 2>err.txt
rc=$?
check "exit 1 at the budget (got $rc)" [ $rc -eq 1 ]
need=$(sed -n "1s/^big\.mg:3:1: error: expression too large: the statement would need more than \([0-9]*\) MB (the budget is $L MB)\$/\1/p" err.txt)
check "the error at line 3, column 1, with the budget ($L MB) and more than it (${need:-?} MB)" [ "${need:-0}" -gt $L ]
check "then the source line and the caret line" sh -c 'sed -n 2p err.txt | grep -qx "y = Expand((a + b + c + d + e + f + g + h + 1)^16)" &&
    sed -n 3p err.txt | grep -qx "^^*"'
check "one diagnostic, nothing after it" [ "$(grep -c ': error: ' err.txt)" -eq 1 ] && [ "$(wc -l <err.txt)" -eq 3 ]
check "the statements before it answered (c0 = 5 in the transcript)" grep -q -- '-> ([0-9]*) c0 = 5' out.txt
check "no C file" [ ! -e big.c ]
if [ -n "$timer" ]; then
    kb=$(tail -1 rss.txt)
    check "mgc's resident size stayed below the budget ($kb KB of $((L * 1024)))" [ "${kb:-999999}" -lt $((L * 1024)) ]
fi

# the same budget is plenty for a small model
sed '/^y = /d' big.mg > small.mg
MGC_MEMORY_LIMIT=$L "$mgc" --no-build small.mg >out2.txt 2>err2.txt
rc=$?
check "a small model under the same budget: exit 0 (got $rc), its C" sh -c "[ $rc -eq 0 ] && [ -s big.c ]"

for v in abc 0 0.5 -3 "40 GB"; do
    MGC_MEMORY_LIMIT="$v" "$mgc" --no-build small.mg >out3.txt 2>err3.txt
    rc=$?
    check "MGC_MEMORY_LIMIT='$v': exit 2 (got $rc) with the reason" sh -c "[ $rc -eq 2 ] &&
        grep -qx \"mgc: error: MGC_MEMORY_LIMIT must be a number of MB, 1 or more, not '$v'\" err3.txt"
done
exit $fail
