#!/bin/sh
# tier: slow
# tests/e2e/driver_messages.sh - the three runtimes say the same thing for the same mistake
# (issue 22 item 4): the C program (libmgrt), NAME.py (runtime/driver.py, under /usr/bin/python3)
# and NAME.m (runtime/driver.m, under GNU Octave), for one script each time.
#   * The command line, which the C and Python programs share: a --set of an unknown name, of a
#     text that is no number, of a number glued to its unit, of a unit of another dimension, an
#     unknown option, --run of no run, --max-rows 0: the same line on standard error, exit 2.
#   * The errors of a run, in all three (NAME.m takes name-value pairs in SI units instead of
#     --set): SolveSetInput that does not converge (a ground link out of reach), tFinal before
#     tInitial, a singular coefficient matrix of ODE(eqs, unknowns) at t = 0.5 (the state at that
#     time is each integrator's, so only its line's form is compared), and for the C and Python
#     programs a missing value.
# Skipped without octave or Python's numpy and scipy.
set -u
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/targets.sh"
oct() {  # oct EXPR: the error lines of EXPR under Octave (its own notices dropped)
    octave --no-gui --norc --eval "$1" 2>&1 >/dev/null | grep ': error' | grep -v 'execution_exception'
}

cat > fb.mg <<'EOF'
% the four-bar of language.md 10.7, two runs
NewtonianFrame N
RigidFrame     A, B, C
Constant       La = 1 m, Lb = 2 m, Lc = 2 m, Ln = 1 m
Variable       qA', qB', qC'
A.RotateZ( N, qA );   B.RotateZ( N, qB );   C.RotateZ( N, qC )
loop> = La*Ax> + Lb*Bx> - Lc*Cx> - Ln*Ny>
Loop[1] = Dot( loop>, Nx> )
Loop[2] = Dot( loop>, Ny> )
qA' = 0;   qB' = 0;   qC' = 0
SolveSetInput( Loop, qB = 30 deg, qC = 35 deg )
Input          qA = 30 deg, tFinal = 1 sec, tStep = 0.5 sec
Output         t sec, qB deg, qC deg
ODE()          correct/Data
Input          qB := 90 deg
ODE()          wrong/Data
EOF
"$mgc" fb.mg >/dev/null 2>&1 && "$mgc" -o fb.py fb.mg >/dev/null 2>&1 && "$mgc" -o fb.m fb.mg >/dev/null 2>&1
check "fb.mg: ./fb, fb.py and fb.m written" test -x fb -a -s fb.py -a -s fb.m

# same C PY DESCRIPTION ARGS...: the C program's and the Python program's standard error and
# exit status for ARGS are the same
same() {
    d=$1; shift
    ./fb -q "$@" >/dev/null 2>c.err; crc=$?
    $py fb.py -q --no-plot "$@" >/dev/null 2>p.err; prc=$?
    check "$d: '$(head -1 c.err)' (exit $crc) in C and Python" sh -c "test $crc -eq $prc -a -s c.err && cmp -s c.err p.err"
    cmp -s c.err p.err || { echo "     C:      $(cat c.err)"; echo "     Python: $(cat p.err)"; }
}
same "--set of an unknown name" --set zz=1
same "--set of no number" --set La=abc
same "--set of a number glued to its unit" --set La=2kg
same "--set of a unit of another dimension" --set "La=1 kg"
same "an unknown option" --bogus
same "--run of no run" --run nope
same "--max-rows 0" --max-rows 0
same "SolveSetInput that does not converge" --set "Ln=6 m"
same "tFinal before tInitial" --set "tFinal=-1 s"

# the errors of a run in NAME.m too: the C program's line
./fb -q --set "Ln=6 m" >/dev/null 2>c.err
check "Octave, 'Ln', 6: the C program's SolveSetInput message" test "$(oct "fb('Ln', 6, 'quiet', true, 'plot', false)")" = "$(cat c.err)"
./fb -q --set "tFinal=-1 s" >/dev/null 2>c.err
check "Octave, 'tFinal', -1: the C program's message" test "$(oct "fb('tFinal', -1, 'quiet', true, 'plot', false)")" = "$(cat c.err)"
./fb -q --set zz=1 >/dev/null 2>c.err
check "Octave, 'zz', 1: the C program's message but for the name-value form" \
    test "$(oct "fb('zz', 1, 'quiet', true, 'plot', false)")" = "fb: error: 'zz' is not a constant, a state or an integration parameter of fb"

# a singular coefficient matrix at t = 0.5, and a missing value
cat > sing.mg <<'EOF'
% ODE( Zero, x' ) whose coefficient (0.5 - t) vanishes at t = 0.5; k has no value
Variable x'
Constant k
Zero[1] = (0.5 - t)*x' - 1
Input x = 1, tFinal = 1, tStep = 0.1
Output t, x, k*x
ODE( Zero, x' ) sing
EOF
"$mgc" sing.mg >/dev/null 2>&1 && "$mgc" -o sing.py sing.mg >/dev/null 2>&1 && "$mgc" -o sing.m sing.mg >/dev/null 2>&1
./sing -q >/dev/null 2>c.err; crc=$?
$py sing.py -q --no-plot >/dev/null 2>p.err; prc=$?
check "a missing value: '$(cat c.err)' (exit $crc) in C and Python" sh -c "test $crc -eq 2 -a $prc -eq 2 && cmp -s c.err p.err"
./sing -q --set k=2 >/dev/null 2>c.err; crc=$?
$py sing.py -q --no-plot --set k=2 >/dev/null 2>p.err; prc=$?
m=$(oct "sing('k', 2, 'quiet', true, 'plot', false)")
check "singular at t = 0.5: '$(head -1 c.err)' (exit $crc) in C, Python and Octave" \
    sh -c "test $crc -eq 1 -a $prc -eq 1 && test \"\$(head -1 c.err)\" = \"\$(head -1 p.err)\" && test \"\$(head -1 c.err)\" = \"\$1\"" sh "$(echo "$m" | head -1)"
check "  ... then the state line 'sing: state: x = N.NNNNNNE+NN' in C and Python" \
    sh -c "sed -n 2p c.err | grep -Eqx 'sing: state: x = [-0-9.]+E[-+][0-9]+' && sed -n 2p p.err | grep -Eqx 'sing: state: x = [-0-9.]+E[-+][0-9]+'"
exit $fail
