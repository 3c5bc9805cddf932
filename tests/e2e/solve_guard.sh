#!/bin/sh
# tests/e2e/solve_guard.sh - a Solve or SolveDt whose equations become singular while the
# program runs is reported with the statement, its line, the unknowns and the time (language.md
# 7.4, issue 25), in C, MATLAB/Octave and Python, instead of dividing by zero:
#  1. Solve( cos(t)*x'' + x, x'' ): x'' = -x/cos(t), singular at t = pi/2; the program exits 1
#     with "NAME: error at t = 1.570796E+00: Solve of line 4 is singular: its equations do not
#     determine x''" and the state line, and keeps the rows before it.
#  2. SolveDt( cos(q)*q' - v, q' ) started at q = 90 deg: singular at t = 0 (cos(pi/2) is
#     6e-17, below 1e-12 of its bound 1), reported before any row (NAME.m and NAME.py:
#     tests/e2e/solve_guard_targets.sh, slow).
#  3. A divisor that cannot vanish (a constant) is not checked: no guard in the C.
set -u
. "$(dirname "$0")/lib/common.sh"
cat > sing.mg <<'MG'
Variable x''
Input x = 1, x' = 0, tFinal = 3, tStep = 0.01
Output t, x, x''
Solve( cos(t)*x'' + x, x'' )
ODE() sing
MG
"$mgc" --units=off sing.mg || { echo "FAIL: mgc sing.mg"; exit 1; }
./sing -q --no-plot 2> err.txt; rc=$?
cat err.txt
check "Solve singular at t = pi/2: exit status 1" [ $rc -eq 1 ]
check "  ... the message names the statement, its line, the unknown and the time" \
    grep -q "^sing: error at t = 1.570796E+00: Solve of line 4 is singular: its equations do not determine x''\$" err.txt
check "  ... and the state" grep -q "^sing: state: x = .*, x' = " err.txt
check "  ... the rows before it are kept" awk 'NR > 5 && NF { n++; if ($1 >= 1.5708) bad = 1 } END { exit !(n >= 150 && !bad) }' sing.1

cat > bead.mg <<'MG'
% a bead whose constraint cos(q)*q' = v degenerates at q = 90 deg
Variable q'
Constant v = 1 rad/s
SolveDt( cos(q)*q' - v, q' )
Input q = 90 deg, tFinal = 1 s, tStep = 0.1 s
Output t s, q rad
ODE() bead
MG
"$mgc" bead.mg || { echo "FAIL: mgc bead.mg"; exit 1; }
./bead -q --no-plot 2> err.txt; rc=$?
cat err.txt
check "SolveDt singular at t = 0: exit status 1" [ $rc -eq 1 ]
check "  ... with its message" grep -q "^bead: error at t = 0.000000E+00: SolveDt of line 4 is singular: its equations do not determine q'\$" err.txt

cat > const.mg <<'MG'
Variable x''
Constant k = 2
Input x = 1, x' = 0, tFinal = 1, tStep = 0.1
Solve( k*x'' + x, x'' )
ODE() const
MG
"$mgc" --units=off --no-build const.mg || { echo "FAIL: mgc const.mg"; exit 1; }
check "a constant divisor has no guard" sh -c '! grep -q "is singular" const.c'
exit $fail
