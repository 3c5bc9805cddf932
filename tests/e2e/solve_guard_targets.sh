#!/bin/sh
# tier: slow
# tests/e2e/solve_guard_targets.sh - tests/e2e/solve_guard.sh's bead in NAME.m (Octave) and
# NAME.py: SolveDt( cos(q)*q' - v, q' ) started at q = 90 deg is singular at t = 0, and the
# program reports it as the C program does, with exit status 1.
set -u
. "$(dirname "$0")/lib/common.sh"
for ext in m py; do
    cat > b_$ext.mg <<MG
% a bead whose constraint cos(q)*q' = v degenerates at q = 90 deg
Variable q'
Constant v = 1 rad/s
SolveDt( cos(q)*q' - v, q' )
Input q = 90 deg, tFinal = 1 s, tStep = 0.1 s
Output t s, q rad
ODE() bead.$ext
MG
    "$mgc" b_$ext.mg || { echo "FAIL: mgc b_$ext.mg"; fail=1; continue; }
    if [ $ext = m ]; then octave --no-gui --norc --eval "exit(bead('quiet', true, 'plot', false))" > out_m.txt 2> err_$ext.txt; rc=$?
    else /usr/bin/python3 bead.py -q --no-plot 2> err_$ext.txt; rc=$?; fi
    grep "^bead" err_$ext.txt
    check "bead.$ext: SolveDt singular at t = 0, exit status 1" [ $rc -eq 1 ]
    check "  ... with its message" grep -q "^bead: error at t = 0.000000E+00: SolveDt of line 4 is singular: its equations do not determine q'\$" err_$ext.txt
done
exit $fail
