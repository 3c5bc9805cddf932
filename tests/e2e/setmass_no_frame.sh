#!/bin/sh
# tests/e2e/setmass_no_frame.sh - language.md 1.1: declarations, SetMass and SetInertia need no
# NewtonianFrame; a script may use a Particle for its mass and integrate its own ODE.
# x'' = -k*x/m with m = 2 lbm = 0.90718474 kg, k = 8 N/m: x = 0.1*cos(sqrt(k/m)*t) m.
set -u
cat > stone.mg <<'MG'
Particle Stone
RigidBody Rock
Stone.SetMass( m = 2 lbm )
Constant r = 0.1 m
Rock.SetMassInertia( mR = 3 kg, J = mR*r^2, J, J )
Constant k = 8 N/m
Variable x''
x'' = -k*x/m
Input x = 0.1 m, x' = 0 m/s, tFinal = 2 s, tStep = 0.25 s
Output t s, x m
ODE() stone
MG
"$MGC" stone.mg 2> err.txt || { echo "FAIL: mgc"; cat err.txt; exit 1; }
[ -s err.txt ] && { echo "FAIL: diagnostics"; cat err.txt; exit 1; }
./stone > /dev/null || { echo "FAIL: ./stone"; exit 1; }
awk '!/^ *[-a-zA-Z(%]/ && NF == 2 {
        w = sqrt(8/0.90718474); d = $2 - 0.1*cos(w*$1); if (d < 0) d = -d; if (d > worst) worst = d; n++ }
     END { printf "%d rows: |x - 0.1*cos(sqrt(k/m)*t)| <= %.2e m (limit 1e-6)\n", n, worst; exit !(n == 9 && worst < 1e-6) }' stone.1
