#!/bin/sh
# tests/e2e/solve_eval.sh - solving and evaluation at compile time (language.md 7.4, 7.7, 7.9), with
# tests/scripts/solve_eval.mg: `ans = Solve(...)` is the column of the solutions and defines no
# unknown; the numeric Solve from guesses converges to the root nearest the guesses (the circle
# u^2 + w^2 = 25 and the line u - w = 1 meet at (4, 3) and (-3, -4): the guesses (3, 2) give the
# first, (-2, -3.5) the second; sin(q) = 1/2 from 20 deg gives 30 deg, from 140 deg 150 deg), to
# 1e-12; EvaluateAtInput and EvaluateToNumber take the Input values so far (a constant declared
# without a value but given one by Input has it: the bug of issue 23) and the listed values in
# their place, with units, element by element; Input( x ) in an expression and in a later Input
# item; GetCoefficient's matrix, row and zero column; FactorLinear equal to its argument.  Also
# the warning when a number fixed at compile time reaches the generated program.
set -u
. "$(dirname "$0")/lib/common.sh"
export LC_ALL=C
"$mgc" --echo "$top/tests/scripts/solve_eval.mg" > out.txt 2> err.txt
check "solve_eval.mg compiles" test $? -eq 0
check "solve_eval.mg: no diagnostics" test ! -s err.txt
[ -s err.txt ] && cat err.txt
while IFS= read -r want; do
    grep -qxF -- "$want" out.txt || { echo "FAIL no line: $want"; fail=1; }
done <<'TXT'
-> (10) ans = [a/2 + b/2;  a/2 - b/2]
-> (12) s2 = 1
-> (14) still = x + y
-> (17) r1 = [4;  3]
-> (19) r2 = [-3;  -4]
-> (22) q1 = 0.5235988
-> (24) q = 2.617994
-> (27) e1 = 15
-> (29) e2 = 3
-> (31) e3 = [10;  6]
-> (33) e4 = 3.141593
-> (35) e5 = 150
-> (37) h = 2.5
-> (40) Co = [a, 0;  2, 0]
-> (42) Row = [a, 7]
-> (44) ShouldBeZero = [0;  0]
-> (51) diff = 0
TXT
# the roots to 1e-12 (the responses show 7 digits)
awk '/^-> \([0-9]+\) err[12q] = / { n++; v = $5 + 0; if (v < 0) v = -v; printf "  %s = %s\n", $3, $5
                                      if (!(v < 1e-12)) bad = 1 }
     END { exit !(n == 3 && !bad) }' out.txt
check "the numeric roots within 1e-12 of the closed forms" test $? -eq 0

# Input( x ) in later Input items; a number computed at compile time that reaches the program warns
cat > ctv.mg <<'MG'
NewtonianFrame N
Particle Q
Variable x''
Constant L1 = 1 m, L2, m = 1 kg, k = 4 N/m
Q.SetMass(m)
Q.Translate(No, x*Nx>)
Input L1 = 3 m
Input L2 = 0.5*Input(L1) m
Input x = Input(L2) m, x' = 0 m/s
wn = EvaluateToNumber(sqrt(k/m))
Q.AddForce(-k*(x - L1)*Nx>)
Solve(Dot(Q.GetDynamics(), Nx>), x'')
Input tFinal = 1 s, tStep = 0.5 s
Output t s, x m, L2 m, wn
ODE() ctv
MG
"$mgc" ctv.mg > /dev/null 2> err.txt
check "ctv.mg compiles" test $? -eq 0
check "the warning of a number fixed at compile time (7.7)" \
    grep -qxF "ctv.mg:10:1: warning: 'wn' is computed at compile time from the values of 'm', 'k'; --set of them will not change it" err.txt
check "one diagnostic" test "$(grep -c ': warning: ' err.txt)" -eq 1
./ctv > /dev/null 2>&1
check "ctv runs" test $? -eq 0
# x(t) = L1 - (L1 - L2) cos(wn t) with L2 = Input(L1)/2 = 1.5 m, wn = 2/s
awk 'NF == 4 && $1 + 0 == $1 { n++; x = 3 - 1.5*cos(2*$1); d = $2 - x; if (d < 0) d = -d
                               if (d > 1e-5 || $3 != 1.5 || $4 != 2) bad = 1 }
     END { exit !(n == 3 && !bad) }' ctv.1
check "Input( L1 ) in the Input items: L2 = 1.5 m, x starts there, wn = 2" test $? -eq 0
exit $fail
