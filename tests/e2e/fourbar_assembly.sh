#!/bin/sh
# tier: slow
# tests/e2e/fourbar_assembly.sh - the four-bar of language.md 10.7 in the C, MATLAB/Octave and
# Python programs: La = 1 m, Lb = 2 m, Lc = 2 m, Ln = 1 m along Ny> from A's pivot, qA = 30 deg,
# guesses qB = 30 deg, qC = 35 deg.  The loop closes where qB = 60 deg + asin(1/4), qC = 60 deg -
# asin(1/4) (the open assembly, 74.47751 and 45.52249 deg; from 2 sin(v) [-sin(u), cos(u)] =
# [-La cos(qA), Ln - La sin(qA)] / Lc with u, v the half sum and half difference of qB, qC) or at
# qB = 240 deg - asin(1/4), qC = 240 deg + asin(1/4) (crossed, -134.4775 and -105.5225 deg),
# which plain Newton steps reach from the same guesses.  SolveSetInput's damped least squares must
# give the open one, to 1e-10 deg in NAME.in's 15 digits, the same in the three programs (NAME.in
# byte for byte); guesses near the crossed assembly give the crossed one; a ground link out of
# reach (Ln = 6 m) gives the same message of 10.7 in the three, after 100 iterations, at the
# least-squares point (coupler and rocker in line: qB - qC = 180 deg).
set -u
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/targets.sh"
oct() {  # oct DIR EXPR: run EXPR in GNU Octave in DIR; its status is what EXPR returns
    (cd "$1" && octave --no-gui --norc --eval "exit($2)" >out 2>err)
}
inval() { awk -v n="$2" '$3 == n { print $NF }' "$1"; }    # a value of NAME.in

cat > fb107.mg <<'EOF'
% the four-bar of language.md 10.7: SolveSetInput finds the assembly nearest the guesses
NewtonianFrame N
RigidFrame     A, B, C                       % crank, coupler, rocker, each rotated about Nz> from N
Constant       La = 1 m, Lb = 2 m, Lc = 2 m, Ln = 1 m
Variable       qA', qB', qC'
A.RotateZ( N, qA );   B.RotateZ( N, qB );   C.RotateZ( N, qC )
loop> = La*Ax> + Lb*Bx> - Lc*Cx> - Ln*Ny>    % the ground link Ln along Ny> from A's pivot
Loop[1] = Dot( loop>, Nx> )
Loop[2] = Dot( loop>, Ny> )
qA' = 0;   qB' = 0;   qC' = 0                % held still: only the assembly at t = 0 matters
SolveSetInput( Loop, qB = 30 deg, qC = 35 deg )
Input          qA = 30 deg
Input          tFinal = 1 sec, tStep = 1 sec
Output         t sec, qB deg, qC deg, Loop[1] m, Loop[2] m
ODE()          fb107
EOF
mkdir -p c m py
cp fb107.mg c/ && (cd c && "$mgc" fb107.mg >/dev/null 2>mgc.err)
check "mgc fb107.mg: the C program, no diagnostic" test $? -eq 0 -a ! -s c/mgc.err
cp fb107.mg m/ && cp fb107.mg py/
(cd m && "$mgc" -o fb107.m fb107.mg 2>../m.err) && (cd py && "$mgc" -o fb107.py fb107.mg 2>../py.err)
check "mgc -o fb107.m, -o fb107.py" test $? -eq 0 -a ! -s m.err -a ! -s py.err

(cd c && ./fb107 -q --record >/dev/null 2>err)
oct m "fb107('quiet', true, 'plot', false, 'record', true)"
(cd py && $py fb107.py -q --no-plot --record >/dev/null 2>err)
for t in c m py; do
    check "$t: fb107.in written" test -s $t/fb107.in
done
qB=$(inval c/fb107.in qB); qC=$(inval c/fb107.in qC)
check "C: the open assembly qB = $qB deg, qC = $qC deg: 60 deg +- asin(1/4) to 1e-10 deg" awk -v b="$qB" -v c="$qC" 'BEGIN {
    d = atan2(1, 1) / 45; s = atan2(0.25, sqrt(1 - 0.0625)) / d
    eb = b - (60 + s); ec = c - (60 - s); exit !(eb * eb < 1e-20 && ec * ec < 1e-20) }'
check "C: language.md's figures, qB = 74.47751 deg, qC = 45.52249 deg" \
    test "$(printf '%.5f %.5f' "$qB" "$qC")" = "74.47751 45.52249"
for t in m py; do
    check "$t: fb107.in is the C program's, byte for byte (qB = $(inval $t/fb107.in qB) deg)" cmp -s c/fb107.in $t/fb107.in
    check "$t: row 1 of fb107.1 is the C program's" test "$(sed -n 6p $t/fb107.1)" = "$(sed -n 6p c/fb107.1)"
done
echo "row 1: $(sed -n 6p c/fb107.1)"

# guesses near the crossed assembly: the crossed assembly
(cd c && ./fb107 -q --record --out near --set "qB=-130 deg" --set "qC=-100 deg" >/dev/null 2>&1)
oct m "fb107('quiet', true, 'plot', false, 'record', true, 'out', 'near', 'qB', -130*pi/180, 'qC', -100*pi/180)"
(cd py && $py fb107.py -q --no-plot --record --out near --set "qB=-130 deg" --set "qC=-100 deg" >/dev/null 2>&1)
qB=$(inval c/near/fb107.in qB); qC=$(inval c/near/fb107.in qC)
check "C, guesses -130 and -100 deg: the crossed assembly qB = $qB, qC = $qC deg (240 deg -+ asin(1/4), less 360)" \
    awk -v b="$qB" -v c="$qC" 'BEGIN { d = atan2(1, 1) / 45; s = atan2(0.25, sqrt(1 - 0.0625)) / d
    eb = b - (-120 - s); ec = c - (-120 + s); exit !(eb * eb < 1e-20 && ec * ec < 1e-20) }'
for t in m py; do
    check "$t: the same crossed assembly, fb107.in byte for byte" cmp -s c/near/fb107.in $t/near/fb107.in
done

# a ground link out of reach: the message of 10.7 in the three
rm -f c/fb107.1 m/fb107.1 py/fb107.1
(cd c && ./fb107 -q --set "Ln=6 m" >/dev/null 2>err6); rc=$?
msg=$(grep SolveSetInput c/err6)
echo "C: $msg"
check "C, Ln = 6 m: exit 1 (got $rc), after 100 iterations, nothing written" \
    sh -c "test $rc -eq 1 -a ! -e c/fb107.1 && echo \"\$1\" | grep -Eqx 'fb107: error: SolveSetInput did not converge: residual [0-9.]+E[-+][0-9]+ after 100 iterations \(qB = [-0-9.e]+, qC = [-0-9.e]+\)'" sh "$msg"
check "C, Ln = 6 m: stopped at the least-squares point, coupler and rocker in line (qB - qC = pi to the digits of %g)" \
    sh -c "echo \"\$1\" | sed 's/.*qB = \([^,]*\), qC = \([^)]*\)).*/\1 \2/' | awk '{ d = \$1 - \$2 - 4 * atan2(1, 1); exit !(d * d < 1e-10) }'" sh "$msg"
oct m "fb107('Ln', 6, 'quiet', true, 'plot', false)"; rc=$?
check "Octave, 'Ln', 6: exit 1 (got $rc), the C program's message, no table" \
    sh -c "test $rc -eq 1 && test \"\$(grep SolveSetInput m/err)\" = \"\$1\" && test ! -e m/fb107.1" sh "$msg"
(cd py && $py fb107.py -q --no-plot --set "Ln=6 m" >/dev/null 2>err6); rc=$?
check "Python, --set Ln=6 m: exit 1 (got $rc), the C program's message, no table" \
    sh -c "test $rc -eq 1 && test \"\$(grep SolveSetInput py/err6)\" = \"\$1\" && test ! -e py/fb107.1" sh "$msg"
# a later `Input qB := 90 deg` ends the solve for the later run (10.7): it starts at 90 deg as
# given, qC at the value the solve gave it, the same in the three programs; 'run' alone too
sed -e 's/^ODE()          fb107$/ODE()          correct\/Data\
Input          qB := 90 deg\
ODE()          wrong\/Data/' fb107.mg > later.mg
for t in c m py; do mkdir -p $t/later && cp later.mg $t/later/; done
(cd c/later && "$mgc" later.mg >/dev/null 2>&1 && ./later -q >/dev/null 2>&1)
(cd m/later && "$mgc" -o later.m later.mg >/dev/null 2>&1)
oct m/later "later('quiet', true, 'plot', false)"
oct m/later "later('quiet', true, 'plot', false, 'run', 'wrong/Data', 'out', 'alone')"
(cd py/later && "$mgc" -o later.py later.mg >/dev/null 2>&1 && $py later.py -q --no-plot >/dev/null 2>&1 &&
    $py later.py -q --no-plot --run wrong/Data --out alone >/dev/null 2>&1)
start=$(sed -n 6p c/later/wrong/Data.1 | awk '{ printf "%.5f %.5f", $2, $3 }')
check "C: the later run starts at qB = 90 deg, qC = 45.52249 deg (got $start)" test "$start" = "90.00000 45.52249"
for t in m py; do
    check "$t: wrong/Data.1's first row is the C program's" test "$(sed -n 6p $t/later/wrong/Data.1)" = "$(sed -n 6p c/later/wrong/Data.1)"
    check "$t: run alone, the same first row" test "$(sed -n 6p $t/later/alone/wrong/Data.1)" = "$(sed -n 6p c/later/wrong/Data.1)"
done
exit $fail
