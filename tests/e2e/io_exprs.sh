#!/bin/sh
# tests/e2e/io_exprs.sh - Input and Output expressions through the same common subexpressions
# and splitting as the right-hand side (issue 25): an energy as an Input, as an Output and as
# a SolveSetInput residual is written in code that grows with its expression DAG, not with
# the expression written out, in C, MATLAB and Python.
#
# The model: the 3-D chain of bench/gen_chain.sh (n = 6 rigid bodies, joints about X and Y in
# turn, relative angles, Kane), whose kinetic energy written out grows like 2^n (each body's
# rotation to N is its parent's times one more rotation, and every entry of it is used twice
# by the next) while its DAG grows like n^2.  Its energy is
#   - an Output (KE, PE and Drift = KE + PE - E0, names the Output function computes through
#     the CSE of the right-hand side: code linear in the DAG, the reference size here),
#   - an Input, E0 = EvaluateToNumber(KE + PE) (the definitions substituted: the whole DAG),
#   - a SolveSetInput residual, KE - Ekin = 0 for q1' (residual terms and Jacobian).
# Before issue 25 the Input was printed written out: at n = 6, one line of 62 KB (4.8 times
# the Output function; n = 8: 303 KB, 11 times; n = 16: 46 MB, 460 times).
# Checked: each of the three functions is within a small factor of the Output function in
# each target; no line of the C over 25,000 characters (a part of 200 terms is ~12,000);
# the C is warning-free under -Wall -Wextra, with and without --no-main; the same bytes on a
# second run; and the program's table: KE(0) = Ekin = 0.3 J (SolveSetInput), Drift(0) = 0
# (E0 is the energy at the start) and the energy conserved to 1e-9 of |E0| over 1 s.
# A SolveSetInput residual of more than 200 terms (sum_{k=1..250} h^k x = 1 with h = 1/2: the
# geometric series, root x = 1/(1 - 2^-250) = 1) is summed in groups of 200 (codegen/walk.c),
# so no line of its function grows with the terms, and the program finds x = 1.  The sign
# function in an Input value and in SolveSetInput's Jacobian (of abs) is defined in the C.
set -u
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/energy_chain.sh"
cc=${CC:-cc}
energy_chain "Input  tFinal = 1 s, tStep = 0.05 s, absError = 1.0E-12, relError = 1.0E-12" || exit 1

# fnsize FILE START: the bytes of the function whose first line matches START, to its end
# (C: the line "}"; MATLAB: "end"; Python: the next "def" or the end of the file)
fnsize() {
    awk -v start="$2" '
        !on && $0 ~ start { on = 1 }
        on && NR > 1 && $0 ~ /^def / && !($0 ~ start) { exit }
        on { n += length($0) + 1 }
        on && ($0 == "}" || $0 == "end") { exit }
        END { print n + 0 }' "$1"
}
longest() { awk '{ if (length($0) > m) m = length($0) } END { print m + 0 }' "$1"; }
# within A B F: A <= F * B + 2000 (and both measured)
within() { awk -v a="$1" -v b="$2" -v f="$3" 'BEGIN { exit !(a > 0 && b > 0 && a <= f * b + 2000) }'; }

"$mgc" --no-build energy_chain.mg >out.txt 2>err.txt
check "energy chain: mgc --no-build exit 0" test $? -eq 0 -a -s energy_chain.c
out=$(fnsize energy_chain.c '^static int model_output[(]')
ini=$(fnsize energy_chain.c '^static int model_initial[(]')
set_=$(fnsize energy_chain.c '^static int model_setinput[(]')
long=$(longest energy_chain.c)
echo "C: $(wc -c < energy_chain.c) bytes, longest line $long; output $out, initial $ini, setinput $set_ bytes"
check "C: the Input E0 = EvaluateToNumber(KE + PE) is within 1.5 times the Output function" within "$ini" "$out" 1.5
check "C: the SolveSetInput function (residual and Jacobian) within 3 times the Output function" within "$set_" "$out" 3
check "C: no line over 25,000 characters ($long)" test "$long" -le 25000
# the initial function shares its subexpressions as locals, as the right-hand side does
nz=$(awk '/^static int model_initial[(]/ { on = 1 } on && /const double mg_z[0-9]* = / { k++ } on && /^}$/ { exit } END { print k + 0 }' energy_chain.c)
check "C: the initial function has common subexpressions as locals ($nz)" test "$nz" -ge 50
$cc -fsyntax-only -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I"$top/runtime" energy_chain.c 2>cc.txt
check "C: no warning under -Wall -Wextra" test $? -eq 0 -a ! -s cc.txt
mkdir -p again && (cd again && "$mgc" --no-build ../energy_chain.mg >/dev/null 2>&1)
check "C: the same bytes on a second run" cmp -s energy_chain.c again/energy_chain.c

# --no-main: the same functions, and the interface
mkdir -p nomain && (cd nomain && "$mgc" --no-main ../energy_chain.mg >out.txt 2>err.txt)
check "--no-main: energy_chain.c and energy_chain.h" test -s nomain/energy_chain.c -a -s nomain/energy_chain.h
(cd nomain && $cc -fsyntax-only -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I"$top/runtime" energy_chain.c 2>cc.txt)
check "--no-main: no warning under -Wall -Wextra" test $? -eq 0 -a ! -s nomain/cc.txt
l=$(longest nomain/energy_chain.c)
check "--no-main: no line over 25,000 characters ($l)" test "$l" -le 25000

# MATLAB and Python: the same walk, parts of 200 operands as locals
"$mgc" --no-build -o energy_chain.m energy_chain.mg >out.txt 2>err.txt
check "NAME.m: written" test $? -eq 0 -a -s energy_chain.m
mo=$(fnsize energy_chain.m '^function col = mdlOutputs[(]')
mi=$(fnsize energy_chain.m '^function \[u, VAR\] = mdlInitial[(]')
ms=$(fnsize energy_chain.m '^function \[mg_f, mg_J, mg_mag\] = mdlSetInput[(]')
l=$(longest energy_chain.m)
echo "NAME.m: $(wc -c < energy_chain.m) bytes, longest line $l; mdlOutputs $mo, mdlInitial $mi, mdlSetInput $ms bytes"
check "NAME.m: mdlInitial within 1.5 times mdlOutputs" within "$mi" "$mo" 1.5
check "NAME.m: mdlSetInput within 3 times mdlOutputs" within "$ms" "$mo" 3
check "NAME.m: no line over 25,000 characters ($l)" test "$l" -le 25000
"$mgc" --no-build -o energy_chain.py energy_chain.mg >out.txt 2>err.txt
check "NAME.py: written" test $? -eq 0 -a -s energy_chain.py
po=$(fnsize energy_chain.py '^def output[(]')
pi=$(fnsize energy_chain.py '^def initial[(]')
ps=$(fnsize energy_chain.py '^def setinput[(]')
l=$(longest energy_chain.py)
echo "NAME.py: $(wc -c < energy_chain.py) bytes, longest line $l; output $po, initial $pi, setinput $ps bytes"
check "NAME.py: initial within 1.5 times output" within "$pi" "$po" 1.5
check "NAME.py: setinput within 3 times output" within "$ps" "$po" 3
check "NAME.py: no line over 25,000 characters ($l)" test "$l" -le 25000

# the program: SolveSetInput gives KE(0) = 0.3 J, E0 is the energy at the start, and the
# energy is conserved (no damping, no input) to 1e-9 of |E0| over the second
"$mgc" energy_chain.mg >out.txt 2>err.txt
check "energy chain: built" test $? -eq 0 -a -x energy_chain
./energy_chain -q >run.txt 2>&1
check "energy chain: the program runs" test $? -eq 0 -a -s energy_chain.1
check "energy chain: KE(0) = Ekin = 0.3 J (SolveSetInput)" awk 'FNR == 6 { exit !($2 > 0.2999995 && $2 < 0.3000005) }' energy_chain.1
check "energy chain: Drift(0) = 0 (E0 = KE + PE at the start)" awk 'FNR == 6 { d = $4 < 0 ? -$4 : $4; e = $2 + $3; if (e < 0) e = -e; exit !(d <= 1e-12 * e) }' energy_chain.1
check "energy chain: 21 rows, the energy conserved to 1e-9 of |E0|" awk '
    FNR <= 5 || NF == 0 { next }
    { rows++; e = $2 + $3 - $4; if (e < 0) e = -e; d = $4 < 0 ? -$4 : $4; if (d > worst) worst = d }
    END { exit !(rows == 21 && worst <= 1e-9 * e) }' energy_chain.1

# a SolveSetInput residual of 250 terms: sum_{k=1..250} h^k x - 1, in groups of 200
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
"$mgc" geo250.mg >out.txt 2>err.txt
check "250-term residual: built" test $? -eq 0 -a -x geo250
ng=$(grep -c '^    const double mg_s[0-9]* = ' geo250.c)
check "250-term residual: its sum and its largest term in groups ($ng locals)" test "$ng" -eq 4
l=$(longest geo250.c)
check "250-term residual: no line over 10,000 characters ($l)" test "$l" -le 10000
./geo250 -q >run.txt 2>&1
check "250-term residual: the program runs" test $? -eq 0 -a -s geo250.1
check "250-term residual: x = 1 and Geo = 1 (the geometric series)" awk 'FNR == 6 { exit !($2 > 0.9999995 && $2 < 1.0000005 && $3 > 0.9999995 && $3 < 1.0000005) }' geo250.1

# the sign function in an Input value, and in SolveSetInput's Jacobian (the derivative of abs):
# the C defines mg_sign for them too (it called an undeclared function)
cat > sign_input.mg <<'EOF2'
Variable x'
Constant a, k = 2
x' = -k*x
Input x = 0.5, a = EvaluateToNumber( sign(x - 0.2) )
Input tFinal = 0.1, tStep = 0.1
Output t, x, a
ODE() sign_input
EOF2
cat > abs_setinput.mg <<'EOF2'
Variable x'
Constant k = 2
x' = -k*x
SolveSetInput( abs(x) - 0.3, x = 0.5 )
Input tFinal = 0.1, tStep = 0.1
Output t, x
ODE() abs_setinput
EOF2
"$mgc" sign_input.mg >out.txt 2>err.txt && ./sign_input -q >run.txt 2>&1
check "sign(...) in an Input value: built without a diagnostic, a = sign(0.3) = 1" \
    sh -c "test ! -s err.txt && awk 'FNR == 6 { exit !(\$3 == 1) }' sign_input.1"
"$mgc" abs_setinput.mg >out.txt 2>err.txt && ./abs_setinput -q >run.txt 2>&1
check "abs(x) - 0.3 = 0 by SolveSetInput (its Jacobian has sign(x)): built, x = 0.3" \
    sh -c "test ! -s err.txt && awk 'FNR == 6 { exit !(\$2 > 0.2999995 && \$2 < 0.3000005) }' abs_setinput.1"
exit $fail
