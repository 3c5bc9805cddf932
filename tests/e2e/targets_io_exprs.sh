#!/bin/sh
# tier: slow
# tests/e2e/targets_io_exprs.sh - the models of io_exprs.sh run as NAME.m (GNU Octave) and
# NAME.py (/usr/bin/python3): an energy as an EvaluateToNumber Input, a SolveSetInput residual
# and Output columns, whose common subexpressions are locals in every target (issue 25), give
# the C program's values:
#   the 3-D chain of bench/gen_chain.sh (n = 6, Kane) with SolveSetInput(KE - Ekin, q1'),
#     E0 = EvaluateToNumber(KE + PE) and Output KE, PE, Drift = KE + PE - E0: row 1 (KE = 0.3 J,
#     Drift = 0) and the table agree with the C program's (lib/tables_agree.sh);
#   the SolveSetInput residual of 250 terms (sum_{k=1..250} h^k x = 1, summed in groups of 200
#     in each target): row 1 (x = 1) is the C program's as printed.
set -u
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/energy_chain.sh"
. "$(dirname "$0")/lib/targets.sh"
oct() {  # oct DIR EXPR: run EXPR in GNU Octave in DIR; its status is what EXPR returns
    (cd "$1" && octave --no-gui --norc --eval "exit($2)" >out 2>err)
}
row1() { sed -n 6p "$1"; }
energy_chain "Input  tFinal = 0.2 s, tStep = 0.02 s, absError = 1.0E-10, relError = 1.0E-10" || exit 1
awk 'BEGIN {
    print "Constant h = 0.5"
    print "Variable x'"'"'"
    printf "Geo = "
    for (k = 1; k <= 250; k++) printf "%sh^%d*x", (k > 1 ? " + " : ""), k
    print ""
    print "x'"'"' = 0"
    print "SolveSetInput( Geo - 1, x = 0.7 )"
    print "Input tFinal = 0.1, tStep = 0.1"
    print "Output t, x, Geo"
    print "ODE() geo250" }' > geo250.mg

for nm in energy_chain geo250; do
    mkdir -p c m py
    (cd c && "$mgc" ../$nm.mg >/dev/null 2>mgc.err && ./$nm -q >/dev/null 2>err &&
        mkdir -p tight && ./$nm -q --out tight --set relError=1e-13 --set absError=1e-13 >/dev/null 2>&1)
    check "$nm: the C program runs" test -s c/$nm.1 -a -s c/tight/$nm.1
    (cd m && "$mgc" -o $nm.m ../$nm.mg >/dev/null 2>mgc.err)
    check "$nm.m: written" test $? -eq 0 -a -s m/$nm.m
    oct m "$nm('quiet', true, 'plot', false)"
    check "$nm.m: Octave runs it" test $? -eq 0 -a -s m/$nm.1
    (cd py && "$mgc" -o $nm.py ../$nm.mg >/dev/null 2>mgc.err && $py $nm.py -q --no-plot >out 2>err)
    check "$nm.py: Python runs it" test $? -eq 0 -a -s py/$nm.1
    for t in m py; do
        r=$(sh "$top/tests/e2e/lib/tables_agree.sh" c/$nm.1 $t/$nm.1 c/tight/$nm.1 1e-12)
        check "$nm, $t: the table agrees with the C program's: $r" test $? -eq 0
    done
done
check "energy chain, C: KE(0) = 0.3 J, Drift(0) = 0" awk 'FNR == 6 { d = $4 < 0 ? -$4 : $4; exit !($2 > 0.2999995 && $2 < 0.3000005 && d < 1e-10) }' c/energy_chain.1
check "geo250, C: x = 1" awk 'FNR == 6 { exit !($2 > 0.9999995 && $2 < 1.0000005) }' c/geo250.1
for t in m py; do
    for nm in energy_chain geo250; do
        check "$nm, $t: row 1 is the C program's as printed ($(row1 c/$nm.1 | cut -c1-60))" test "$(row1 $t/$nm.1)" = "$(row1 c/$nm.1)"
    done
done
exit $fail
