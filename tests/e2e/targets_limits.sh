#!/bin/sh
# tier: slow
# tests/e2e/targets_limits.sh - the flat sum of 20,000 terms of expr_limits.sh (language.md 0.12)
# in the Python target: NAME.py computes it in parts too (locals of 200 terms), so no line of
# flat20k.py is over 10,000 characters, it runs, and its x(1) agrees within 1e-5 with the C
# program of the closed form sum_{k<n} x^k = (1 - x^n)/(1 - x) (expr_limits.sh checks that the
# C program of the 20,000 terms agrees with that one within 1e-6).
set -u
. "$(dirname "$0")/lib/common.sh"
py=/usr/bin/python3
[ -x $py ] && $py -c "import numpy, scipy" 2>/dev/null || { echo "no /usr/bin/python3 with numpy and scipy (make deps-check)"; exit 77; }
# x'' = x^0*sin(x) + x^1*sin(x) + ... + x^19999*sin(x), as in expr_limits.sh
awk 'BEGIN {
    print "Variable x'"''"'"
    printf "x'"''"' = "
    for (i = 0; i < 20000; i++) printf "%sx^%d*sin(x)", (i ? " + " : ""), i
    print ""
    print "Input x = 0.1, x'"'"' = 0, tFinal = 1, tStep = 0.1\nOutput t, x\nODE() flat20k"
}' > flat20k.mg
cat > closed.mg <<'EOF2'
Variable x''
x'' = sin(x)*(1 - x^20000)/(1 - x)
Input x = 0.1, x' = 0, tFinal = 1, tStep = 0.1
Output t, x
ODE() closed
EOF2
"$mgc" closed.mg >out.txt 2>err.txt && ./closed -q
check "the closed form: built and run in C" test -s closed.1
"$mgc" -o flat20k.py flat20k.mg >out.txt 2>err.txt
check "20,000-term sum: mgc writes flat20k.py" test $? -eq 0 -a -s flat20k.py
check "20,000-term sum: flat20k.py has no line over 10,000 characters" \
    awk '{ if (length($0) > 10000) bad = 1 } END { exit bad }' flat20k.py
$py flat20k.py -q --no-plot >py.txt 2>&1
check "20,000-term sum: flat20k.py runs" test $? -eq 0 -a -s flat20k.1
check "20,000-term sum: Python's x(1) agrees with the closed form's in C within 1e-5" awk '
    FILENAME == ARGV[1] && FNR == 16 { c = $2 } FILENAME == ARGV[2] && FNR == 16 { p = $2 }
    END { d = c - p; if (d < 0) d = -d; exit !(c > 0 && d <= 1e-5 * c) }' closed.1 flat20k.1
exit $fail
