#!/bin/sh
# tests/e2e/long_calls.sh - calls with long argument lists (issue 26: a call of 65 or more
# arguments was a SIGSEGV, eval/ kept `Ex *args[64]`; no fixed-size argument arrays): the
# program computes max of 65 symbolic arguments (a*k*q, k = 65 ... 1: 130 q with a = 2), min
# of 1000 numbers (4, the first) and max of 1000 symbolic ones (2000 q); its table at t = 0
# and t = 0.1 (q = exp(-t)) to 1e-6 relative; and mgc accepts 1000 arguments of every
# function of `mgc --commands` with an open count (max, min, ...).
set -u
. "$(dirname "$0")/lib/common.sh"
[ -f "$top/build/libmgrt.a" ] || { echo "libmgrt is not built"; exit 77; }
list() {  # list N FORMAT: FORMAT of k (and of N+1-k) for k = 1 ... N, comma-separated
    awk -v n="$1" -v f="$2" 'BEGIN { for (k = 1; k <= n; k++) printf (k > 1 ? ", " : "") f, n + 1 - k, k; print "" }'
}
{
    echo "Constant a = 2"
    echo "Variable q'"
    echo "q' = -q"
    echo "x = max($(list 65 'a*%d*q'))"
    echo "y = min($(list 1000 '%.0s%d+3'))"
    echo "z = max($(list 1000 'a*%d*q'))"
    echo "Input q = 1, tFinal = 0.1, tStep = 0.1"
    echo "Output x, y, z"
    echo "ODE() long"
} > long.mg
"$mgc" long.mg >out.txt 2>err.txt
rc=$?
check "mgc builds the program (exit $rc)" [ $rc -eq 0 ]
[ $rc -eq 0 ] && ./long -q >run.txt 2>&1
check "the program runs" [ -s long.1 ]
awk -v e="$(awk 'BEGIN { printf "%.17g", exp(-0.1) }')" '
    $1 ~ /^[-+0-9.]+E[-+][0-9]+$/ { r++; q = r == 1 ? 1 : e
        if (!ok($1, 130 * q) || !ok($2, 4) || !ok($3, 2000 * q)) { print "row " r ": " $0; bad = 1 } }
    function ok(v, w) { return (v - w < 0 ? w - v : v - w) <= 1e-6 * w }
    END { exit bad || r != 2 }' long.1
check "x = 130 q, y = 4, z = 2000 q at t = 0 and 0.1" [ $? -eq 0 ]

# every function with an open count, and statements and methods, with 1000 arguments: no signal
args=$(list 1000 '%.0sa*%d')
"$mgc" --commands | awk -F'\t' '($5 == "any" || $5 ~ /\.\.n$/) && $2 == "function" { print $1 }' >fns.txt
n=0; bad=0
while read -r f; do
    n=$((n + 1))
    printf 'Constant a = 2\nx = %s(%s)\n' "$f" "$args" >f.mg
    "$mgc" --no-build f.mg >/dev/null 2>f.err
    rc=$?
    if [ $rc -gt 1 ] || ! { [ $rc -eq 0 ] || grep -q '^f\.mg:2:[0-9]*: error: ' f.err; }; then
        echo "FAIL $f with 1000 arguments: exit $rc $(head -1 f.err)"; bad=1
    fi
done <fns.txt
check "$n functions of an open count with 1000 arguments: exit 0, or 1 with a diagnostic at the call" [ $bad -eq 0 -a $n -ge 5 ]
exit $fail
