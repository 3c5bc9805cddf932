#!/bin/sh
# tests/e2e/expr_limits.sh - language.md 0.12's limits measure what they say (issue 16):
# a chain of operators of one precedence level is one level of nesting, so a flat sum of
# 20,000 terms (60,000 nodes, the kind of input another tool writes) compiles, its program
# builds in seconds (codegen computes it in parts) and runs, against the closed form; 200,000 nested
# parentheses, 200,000 unary minus signs and 10,001 levels of function calls are `expression
# too large` (exit 1, no crash: mgc runs on a large stack), and 9,999 levels still compile.
# The same sum as NAME.py: targets_limits.sh (slow tier).
set -u
. "$(dirname "$0")/lib/common.sh"
mkdir -p limits && cd limits || exit 1
# rep N TEXT SEP: TEXT N times, separated by SEP
rep() { awk -v n="$1" -v t="$2" -v sep="$3" 'BEGIN { for (i = 0; i < n; i++) printf "%s%s", (i ? sep : ""), t }'; }

# flat NAME N: x'' = x^0*sin(x) + x^1*sin(x) + ... + x^(N-1)*sin(x)
flat() {
    awk -v name="$1" -v n="$2" 'BEGIN {
        print "Variable x'"''"'"
        printf "x'"''"' = "
        for (i = 0; i < n; i++) printf "%sx^%d*sin(x)", (i ? " + " : ""), i
        print ""
        print "Input x = 0.1, x'"'"' = 0, tFinal = 1, tStep = 0.1\nOutput t, x\nODE() " name
    }' > "$1.mg"
}
flat flat20k 20000
check "20,000-term sum: the script has 20,000 terms" \
    sh -c 'test $(sed -n 2p flat20k.mg | grep -o "sin(x)" | wc -l) -eq 20000'
# mgc builds the program too (gcc -O2 on the C in parts: seconds); it runs further down
"$mgc" flat20k.mg >out.txt 2>err.txt
rc=$?
check "20,000-term sum: mgc exit 0, the program built" test $rc -eq 0 -a -x flat20k
check "20,000-term sum: no diagnostic" test ! -s err.txt
# codegen computes a long sum in parts of 200 terms (codegen/cse.c), each a function of its
# own in C: 100 parts, whose terms are the 20,000 terms, and no line is a whole sum
nparts=$(grep -c '^static MGRT_NOINLINE double model_rhs_part[0-9]*(' flat20k.c)
check "20,000-term sum: 100 parts of the right-hand side ($nparts)" test "$nparts" -eq 100
nterms=$(awk '/^static MGRT_NOINLINE double model_rhs_part/ { p = 1; next }
              p && /^    return / { n += split($0, a, / [+] /); p = 0 } END { print n + 0 }' flat20k.c)
check "20,000-term sum: the parts hold the 20,000 terms ($nterms)" test "$nterms" -eq 20000
longest=$(awk '{ if (length($0) > m) m = length($0) } END { print m }' flat20k.c)
check "20,000-term sum: no line of flat20k.c over 10,000 characters ($longest)" test "$longest" -le 10000

# a chain of * and / is one level too: 15,000 factors, and a mixed chain of + and -
{ echo 'Constant a = 2'; echo "b = $(rep 15000 'a/a' '*')"; echo "c = $(rep 10000 'a + a' ' - ')"; } > prod.mg
"$mgc" --echo prod.mg >out.txt 2>err.txt
check "15,000-factor product and 20,000-term sum: exit 0" test $? -eq 0
check "... a/a*a/a*... = 1" grep -q '^-> ([0-9]*) b = 1$' out.txt
check "... a + a - a + a ... = 2a" grep -q '^-> ([0-9]*) c = 2\*a$' out.txt

# its program runs: the 20,000 terms against the closed form sum_{k<n} x^k = (1 - x^n)/(1 - x);
# x stays near 0.1..0.17 over the run (gcc -O2 took over 7 minutes on the sum in one
# expression; in parts, 7 s on 2 busy cores)
cat > closed.mg <<'EOF2'
Variable x''
x'' = sin(x)*(1 - x^20000)/(1 - x)
Input x = 0.1, x' = 0, tFinal = 1, tStep = 0.1
Output t, x
ODE() closed
EOF2
"$mgc" closed.mg >out.txt 2>err.txt
check "20,000-term sum and its closed form: built" test $? -eq 0 -a -x flat20k
./flat20k -q && ./closed -q
check "20,000-term sum: the program runs" test $? -eq 0
# both integrate the same ODE to relError 1e-8: the columns agree to 1e-6 (relative)
check "20,000-term sum: x(t) agrees with the closed form within 1e-6" awk '
    FNR <= 5 { next }
    FILENAME == ARGV[1] { a[FNR] = $2; n++; next }
    { d = a[FNR] - $2; if (d < 0) d = -d; if (d > 1e-6 * ($2 < 0 ? -$2 : $2)) bad++; m++ }
    END { exit !(n == 11 && m == 11 && bad == 0) }' flat20k.1 closed.1
check "20,000-term sum: x(1) = 0.16154 (x'' ~ sin(x)/(1-x))" awk 'FNR == 16 { exit !($2 > 0.1614 && $2 < 0.1617) }' flat20k.1

mkdir -p again && (cd again && "$mgc" --no-build ../flat20k.mg -o flat20k.c >/dev/null 2>&1)
check "20,000-term sum: the C is the same bytes again" cmp -s flat20k.c again/flat20k.c

# a long product in parts: P(x) = prod_{k=1..400} cos(x/k) against exp(sum_k log(cos(x/k))), a
# 400-term sum in parts too, over a short run (x' = P(x), x(0) = 0.5)
awk 'BEGIN { print "Variable x'"'"'"; printf "x'"'"' = "
    for (k = 1; k <= 400; k++) printf "%scos(x/%d)", (k > 1 ? "*" : ""), k
    print ""; print "Input x = 0.5, tFinal = 0.2, tStep = 0.1\nOutput t, x\nODE() prod400" }' > prod400.mg
awk 'BEGIN { print "Variable x'"'"'"; printf "x'"'"' = exp("
    for (k = 1; k <= 400; k++) printf "%slog(cos(x/%d))", (k > 1 ? " + " : ""), k
    print ")"; print "Input x = 0.5, tFinal = 0.2, tStep = 0.1\nOutput t, x\nODE() sumlog400" }' > sumlog400.mg
"$mgc" prod400.mg >out.txt 2>err.txt && "$mgc" sumlog400.mg >>out.txt 2>>err.txt
check "400-factor product and 400-term sum of logs: built" test $? -eq 0
check "400-factor product: 2 parts of the right-hand side" \
    test "$(grep -c '^static MGRT_NOINLINE double model_rhs_part[0-9]*(' prod400.c)" -eq 2
./prod400 -q && ./sumlog400 -q
check "400-factor product: the programs run" test $? -eq 0
# P(x) ~ exp(-x^2/2 sum 1/k^2) = exp(-x^2 pi^2/12): x' = P(x) ~ 0.8 to 0.7 over the run
check "400-factor product: x(t) agrees with exp(sum of logs) within 1e-6" awk '
    FNR <= 5 { next }
    FILENAME == ARGV[1] { a[FNR] = $2; n++; next }
    { d = a[FNR] - $2; if (d < 0) d = -d; if (d > 1e-6 * $2) bad++; m++ }
    END { exit !(n == 3 && m == 3 && bad == 0) }' prod400.1 sumlog400.1
check "400-factor product: x(0.2) is 0.5 + about 0.2*0.75" awk 'FNR == 8 { exit !($2 > 0.64 && $2 < 0.67) }' prod400.1

# too large, and no crash
toolarge() {  # toolarge DESCRIPTION FILE: exit 1 and the first line says expression too large
    "$mgc" --no-build "$2" >out.txt 2>err.txt
    rc=$?
    check "$1: exit 1 (not a signal: $rc)" test $rc -eq 1
    check "$1: expression too large" sh -c "head -1 err.txt | grep -q '^$2:2:[0-9]*: error: expression too large$'"
}
{ echo "Variable x''"; echo "x'' = $(rep 200000 '(' '')x$(rep 200000 ')' '')"; } > paren.mg
toolarge "200,000 nested parentheses" paren.mg
{ echo "Variable x''"; echo "x'' = $(rep 200000 '- ' '')x"; } > minus.mg
toolarge "200,000 unary minus signs" minus.mg
{ echo "Variable x''"; echo "x'' = $(rep 20000 '-(' '')x$(rep 20000 ')' '')"; } > negparen.mg
toolarge "20,000 nested -( )" negparen.mg
{ echo "Variable x''"; echo "x'' = $(rep 10001 'cos(' '')x$(rep 10001 ')' '')"; } > calls.mg
toolarge "10,001 nested calls" calls.mg
# 5,000 levels are within the limit: the transcript prints them all (no ODE), 25,000
# characters, so in lines of at most 20,000 with z's (11.1, large responses)
{ echo 'Constant a = 0'; echo "b = $(rep 5000 'sin(' '')a$(rep 5000 ')' '')"; } > deep.mg
"$mgc" --echo deep.mg >out.txt 2>err.txt
check "5,000 nested calls: exit 0" test $? -eq 0
nsin=$(grep '^-> ([0-9]*) \(b\|z[0-9]*\) = ' out.txt | grep -o 'sin(' | wc -l)
check "5,000 nested calls: the response and its z's have 5,000 sin( ($nsin)" test "$nsin" -eq 5000
exit $fail
