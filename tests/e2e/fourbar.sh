#!/bin/sh
# tests/e2e/fourbar.sh - inputs/fourbar.mg (issue 15): SolveSetInput (language.md 10.7) gives
# angles that close the loop at t = 0 to 10.7's test, 1e-12 (1 + the largest term: L1 = 0.4 m),
# that is 1.4e-12 m; over the run
# with consistent values the loop residual stays below 1e-8 of it; a --set of a guess is still
# solved; a --set of a link length changes the solved angles; both runs' tables are written in
# their directories; the perturbed run's loop error decays as Dp (1 + b t) exp(-b t), the
# solution of e'' + 2 b e' + b^2 e = 0 from e = Dp, e' = 0, with the b of its `Input b :=`;
# LB = 1 m cannot close the loop (LB - LC = 0.7 m > |Q - Ae| = 0.36 m): the message of 10.7
# after 100 iterations, at the least-squares point, where coupler and rocker lie along Ae -> Q.
set -u
. "$(dirname "$0")/lib/common.sh"
has() { grep -qF -- "$2" "$1"; }
# the largest |Loop[1]|, |Loop[2]| (columns 5, 6) over rows FIRST..LAST of a table
maxloop() { awk -v a="$2" -v b="$3" 'NR >= a + 5 && NR <= b + 5 { for (i = 5; i <= 6; i++) { v = $i < 0 ? -$i : $i; if (v > m) m = v } } END { printf "%.3e", m }' "$1"; }
below() { awk -v x="$1" -v y="$2" 'BEGIN { exit !(x + 0 < y + 0) }'; }
col() { sed -n "$((5 + $2))p" "$1" | awk -v c="$3" '{ print $c }'; }

cp "$top/inputs/fourbar.mg" .
"$mgc" fourbar.mg 2>err.txt
check "fourbar.mg compiles without a diagnostic" test $? -eq 0 -a ! -s err.txt
./fourbar -q
check "run 1 writes correct/fourbar.1" test -s correct/fourbar.1
check "run 2 writes perturbed/fourbar.1" test -s perturbed/fourbar.1
r0=$(maxloop correct/fourbar.1 1 1)
check "t = 0: the loop closes to 10.7's test (1.4e-12 m; got $r0 m)" below "$r0" 1.4e-12
rall=$(maxloop correct/fourbar.1 1 201)
check "the consistent run: the loop residual stays below 1e-8 of L1 (4e-9 m; got $rall m over 201 rows)" below "$rall" 4e-9
# the solved angles: Be = Ae + LB Bx> = Q + LC Cx> with qA = 60 deg
qB=$(col correct/fourbar.1 1 3); qC=$(col correct/fourbar.1 1 4)
check "the solved angles close the loop in closed form (qB = $qB, qC = $qC deg)" awk -v b="$qB" -v c="$qC" 'BEGIN {
    d = atan2(1, 1) / 45; ax = 0.1*cos(60*d); ay = 0.1*sin(60*d)
    ex = ax + 0.35*cos(b*d) - 0.4 - 0.3*cos(c*d); ey = ay + 0.35*sin(b*d) - 0.3*sin(c*d)
    exit !(ex*ex + ey*ey < 1e-12) }'
cp correct/fourbar.1 default.1
./fourbar -q --run correct/fourbar --set "qB=10 deg"
check "--set qB=10 deg (a guess): still solved, to the same angles" test "$(col correct/fourbar.1 1 3)" = "$qB" -a "$(col correct/fourbar.1 1 4)" = "$qC"
./fourbar -q --run correct/fourbar --set "LB=0.36 m"
qB2=$(col correct/fourbar.1 1 3); r2=$(maxloop correct/fourbar.1 1 1)
check "--set LB=0.36 m: other angles (qB = $qB2 deg, not $qB)" test "$qB2" != "$qB"
check "--set LB=0.36 m: the loop still closes at t = 0 ($r2 m, below 1.4e-12 m)" below "$r2" 1.4e-12
check "--set LB=0.36 m: qB in closed form" awk -v b="$qB2" -v c="$(col correct/fourbar.1 1 4)" 'BEGIN {
    d = atan2(1, 1) / 45; ax = 0.1*cos(60*d); ay = 0.1*sin(60*d)
    ex = ax + 0.36*cos(b*d) - 0.4 - 0.3*cos(c*d); ey = ay + 0.36*sin(b*d) - 0.3*sin(c*d)
    exit !(ex*ex + ey*ey < 1e-12) }'
# the perturbed run: Loop[1] = Dp (1 + b t) exp(-b t), Dp = 2 mm, b = 40 1/s
check "the perturbed run starts 2 mm open" test "$(col perturbed/fourbar.1 1 5)" = "2.000000E-03"
check "the perturbed run's error decays as Dp (1 + b t) exp(-b t), b = 40 1/s (rows of t <= 0.2 s)" awk 'NR > 5 && NR <= 26 {
    e = 0.002*(1 + 40*$1)*exp(-40*$1); d = $5 - e; if (d < 0) d = -d; if (d > 1e-8) bad = 1 } END { exit bad }' perturbed/fourbar.1
# a link length that cannot close the loop
rm -rf correct perturbed
./fourbar -q --set "LB=1 m" 2>err.txt
check "--set LB=1 m (no closed loop): exit 1" test $? -eq 1
check "  ... the message of 10.7" grep -Eq "^correct/fourbar: error: SolveSetInput did not converge: residual [0-9.]+E[-+][0-9]+ after 100 iterations \(qB = [-0-9.e]+, qC = [-0-9.e]+, qB' = [-0-9.e]+, qC' = [-0-9.e]+\)$" err.txt
# the least squares of |Ae + LB Bx> - Q - LC Cx>|: Bx> = Cx> along Q - Ae, |loop| = 0.7 m - |Q - Ae|
check "  ... at the least-squares point: qB = qC = the direction of Q - Ae, |loop| = LB - LC - |Q - Ae|" awk '{
    if (!match($0, /residual [^ ]+ /)) exit 1; r = substr($0, RSTART + 9, RLENGTH - 10) + 0
    if (!match($0, /qB = [^,]+,/)) exit 1; b = substr($0, RSTART + 5, RLENGTH - 6) + 0
    if (!match($0, /qC = [^,]+,/)) exit 1; c = substr($0, RSTART + 5, RLENGTH - 6) + 0
    d = atan2(1, 1) / 45; ux = 0.4 - 0.1*cos(60*d); uy = -0.1*sin(60*d); a = atan2(uy, ux)
    g = 0.7 - sqrt(ux*ux + uy*uy)       # the gap; its larger component is the residual
    exit !((b - a)^2 < 1e-11 && (c - a)^2 < 1e-11 && (r - g * cos(a))^2 < 0.01^2) }' err.txt
[ $fail -eq 0 ] || cat err.txt
check "  ... and nothing written" test ! -e correct -a ! -e perturbed

cat > bad.mg <<'EOF2'
Constant L = 1 m, k
Variable x'', y''
x'' = -x
y'' = -y
Eq[1] = x^2 + y^2 - L^2
Eq[2] = x - y
SolveSetInput( Eq, x = 1 m, y = 0 m, k = 2 )
SolveSetInput( Eq, x = 1 m, L = 2 m )
SolveSetInput( Eq, x'' = 1, y = 0 )
EOF2
"$mgc" bad.mg 2>err.txt
check "SolveSetInput errors: exit 1" test $? -eq 1
check "  ... 2 equations, 3 unknowns" has err.txt "bad.mg:7:1: error: SolveSetInput expects as many equations as unknowns: 2 equations, 3 unknowns"
check "  ... x'' is not a state" has err.txt "bad.mg:9:20: error: 'x''' cannot be solved by SolveSetInput: it is not a state or a constant that takes an Input value"
exit $fail
