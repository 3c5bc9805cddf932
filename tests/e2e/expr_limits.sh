#!/bin/sh
# tests/e2e/expr_limits.sh - language.md 0.12's limits measure what they say (issue 16):
# a chain of operators of one precedence level is one level of nesting, so a flat sum of
# 20,000 terms (60,000 nodes, the kind of input another tool writes) compiles; 200,000 nested
# parentheses, 200,000 unary minus signs and 10,001 levels of function calls are `expression
# too large` (exit 1, no crash: mgc runs on a large stack), and 9,999 levels still compile.
set -u
top=${MGC_TOP:-$(cd "$(dirname "$0")/../.." && pwd)}
mgc=${MGC:-$top/mgc}
[ -x "$mgc" ] || { echo "mgc is not built"; exit 77; }
py=/usr/bin/python3
[ -x $py ] || { echo "no /usr/bin/python3"; exit 77; }
fail=0
check() {  # check DESCRIPTION COMMAND...
    d=$1; shift
    if "$@"; then echo "ok   $d"; else echo "FAIL $d"; fail=1; fi
}
mkdir -p limits && cd limits || exit 1

# flat NAME N: x'' = x^0*sin(x) + x^1*sin(x) + ... + x^(N-1)*sin(x)
flat() {
    $py - "$1" "$2" <<'EOF2'
import sys
name, n = sys.argv[1], int(sys.argv[2])
with open(name + '.mg', 'w') as f:
    f.write("Variable x''\n")
    f.write("x'' = " + ' + '.join('x^%d*sin(x)' % i for i in range(n)) + "\n")
    f.write("Input x = 0.1, x' = 0, tFinal = 1, tStep = 0.1\nOutput t, x\nODE() " + name + "\n")
EOF2
}
flat flat20k 20000
"$mgc" --no-build flat20k.mg >out.txt 2>err.txt
rc=$?
check "20,000-term sum: mgc exit 0" test $rc -eq 0
check "20,000-term sum: no diagnostic" test ! -s err.txt
check "20,000-term sum: flat20k.c holds all 20,000 terms" \
    sh -c 'test $(grep "^    dy\[1\] = " flat20k.c | grep -o "mg_z1" | wc -l) -eq 20000'

# a chain of * and / is one level too: 15,000 factors, and a mixed chain of + and -
$py -c "
print('Constant a = 2')
print('b = ' + '*'.join(['a/a'] * 15000))
print('c = ' + ' - '.join(['a + a'] * 10000))
" > prod.mg
"$mgc" --echo prod.mg >out.txt 2>err.txt
check "15,000-factor product and 20,000-term sum: exit 0" test $? -eq 0
check "... a/a*a/a*... = 1" grep -q '^-> ([0-9]*) b = 1$' out.txt
check "... a + a - a + a ... = 2a" grep -q '^-> ([0-9]*) c = 2\*a$' out.txt

# its program runs: 1,000 terms (gcc takes long over 20,000), against the closed form
# sum_{k<n} x^k = (1 - x^n)/(1 - x); x stays near 0.1..0.17 over the run
flat flat1k 1000
cat > closed.mg <<'EOF2'
Variable x''
x'' = sin(x)*(1 - x^1000)/(1 - x)
Input x = 0.1, x' = 0, tFinal = 1, tStep = 0.1
Output t, x
ODE() closed
EOF2
"$mgc" flat1k.mg >out.txt 2>err.txt && "$mgc" closed.mg >>out.txt 2>>err.txt
check "1,000-term sum and its closed form: built" test $? -eq 0
./flat1k -q && ./closed -q
check "1,000-term sum: the program runs" test $? -eq 0
# both integrate the same ODE to relError 1e-8: the columns agree to 1e-6 (relative)
check "1,000-term sum: x(t) agrees with the closed form within 1e-6" awk '
    FNR <= 5 { next }
    FILENAME == ARGV[1] { a[FNR] = $2; n++; next }
    { d = a[FNR] - $2; if (d < 0) d = -d; if (d > 1e-6 * ($2 < 0 ? -$2 : $2)) bad++; m++ }
    END { exit !(n == 11 && m == 11 && bad == 0) }' flat1k.1 closed.1
check "1,000-term sum: x(1) = 0.16154 (x'' ~ sin(x)/(1-x))" awk 'FNR == 16 { exit !($2 > 0.1614 && $2 < 0.1617) }' flat1k.1

# too large, and no crash
toolarge() {  # toolarge DESCRIPTION FILE: exit 1 and the first line says expression too large
    "$mgc" --no-build "$2" >out.txt 2>err.txt
    rc=$?
    check "$1: exit 1 (not a signal: $rc)" test $rc -eq 1
    check "$1: expression too large" sh -c "head -1 err.txt | grep -q '^$2:2:[0-9]*: error: expression too large$'"
}
$py -c "n=200000; print(\"Variable x''\"); print(\"x'' = \" + '('*n + 'x' + ')'*n)" > paren.mg
toolarge "200,000 nested parentheses" paren.mg
$py -c "n=200000; print(\"Variable x''\"); print(\"x'' = \" + '- '*n + 'x')" > minus.mg
toolarge "200,000 unary minus signs" minus.mg
$py -c "n=20000; print(\"Variable x''\"); print(\"x'' = \" + '-('*n + 'x' + ')'*n)" > negparen.mg
toolarge "20,000 nested -( )" negparen.mg
$py -c "n=10001; print(\"Variable x''\"); print(\"x'' = \" + 'cos('*n + 'x' + ')'*n)" > calls.mg
toolarge "10,001 nested calls" calls.mg
# 5,000 levels are within the limit: the transcript prints them all (no ODE)
$py -c "n=5000; print('Constant a = 0'); print('b = ' + 'sin('*n + 'a' + ')'*n)" > deep.mg
"$mgc" --echo deep.mg >out.txt 2>err.txt
check "5,000 nested calls: exit 0" test $? -eq 0
nsin=$(grep '^-> ([0-9]*) b = ' out.txt | grep -o 'sin(' | wc -l)
check "5,000 nested calls: the response has 5,000 sin( ($nsin)" test "$nsin" -eq 5000
exit $fail
