#!/bin/sh
# tests/e2e/reset_angular.sh - language.md 3.2, 3.5: assignments to w_B_A> and alf_B_A> set
# them like SetAngularVelocity/SetAngularAcceleration, also for A above B's parent (the change
# of variables to body-fixed angular-velocity measures), and Kane's method uses them.
# Wheel D rotated relative to C, C relative to N; w_D_N> = wy*Cy> + wz*Cz> by assignment, and
# alf_D_N> = Dt(w_D_N>, D) + c*Cz>: an angular acceleration that differs from the derived one.
# Adding c*Cz> to alf is the same, in Kane's equations, as a torque -c*Dot(I_D>>, Cz>) on D
# with the derived alf (Fr* = -(I.alf + w x I.w).dw/du): the equations of both scripts must be
# equal at random values (|difference| < 1e-9), and those of a script without the alf
# assignment must not (so the test fails if the assignment is ignored).
set -u
head='NewtonianFrame N
RigidFrame C
RigidBody D
Constant Ix = 0.3 kg*m^2, Iy = 0.5 kg*m^2, Iz = 0.7 kg*m^2, c = 0.25 rad/s^2, Tq = 0.1 N*m
Variable qA'"'"', qS'"'"', wy'"'"', wz'"'"'
D.SetMass( m = 2 kg )
D.SetInertia( Dcm, Ix, Iy, Iz )
C.RotateZ( N, qA )
D.RotatePositiveY( C, qS )
Dcm.Translate( No, 0> )
qA'"'"' = wz
qS'"'"' = wy
w_D_N> = wy*Cy> + wz*Cz>
D.AddTorque( Tq*Cz> )
SetGeneralizedSpeed( wy, wz )'
tail='Dynamics = System.GetDynamicsKane()
Input qA = 0.1 rad, qS = 0.2 rad, wy = 0.3 rad/s, wz = 0.4 rad/s, tFinal = 1 s
Output t s, wz rad/s
ODE( Dynamics, wy'"'"', wz'"'"' ) reset'
{ echo "$head"; echo "alf_D_N> = Dt( D.GetAngularVelocity(N), D ) + c*Cz>"; echo "$tail"; } > assigned.mg
{ echo "$head"; echo "I>> = Ix*Dx>*Dx> + Iy*Dy>*Dy> + Iz*Dz>*Dz>"; echo "D.AddTorque( -c*Dot(I>>, Cz>) )"; echo "$tail"; } > torque.mg
{ echo "$head"; echo "$tail"; } > derived.mg
for f in assigned torque derived; do
    "$MGC" --echo $f.mg > $f.txt 2> $f.err || { echo "FAIL: mgc $f.mg"; cat $f.err; exit 1; }
    [ -s $f.err ] && { echo "FAIL: diagnostics for $f.mg"; cat $f.err; exit 1; }
done
grep -qxF -- "-> (27) w_D_N> = wy*Cy> + wz*Cz>" assigned.txt || { echo "FAIL: response of w_D_N>"; grep -- '->' assigned.txt; exit 1; }
grep -qxF -- "-> (32) alf_D_N> = -wy*wz*Cx> + wy'*Cy> + (c+wz')*Cz>" assigned.txt \
    || { echo "FAIL: response of alf_D_N>"; grep -- '->' assigned.txt; exit 1; }
vals="qA = 0.37, qS = 0.61, wy = 0.29, wz = -0.83, wy' = 1.9, wz' = -0.7, Ix = 0.3, Iy = 0.5, Iz = 0.7, c = 0.25, Tq = 0.1"
dyn() { grep -F -- ") Dynamics[$2] = " $1.txt | sed 's/^-> ([0-9]*) [^ ]* = //'; }
{
    echo "Constant Ix, Iy, Iz, c, Tq"
    echo "Variable qA', qS', wy', wz'"
    for i in 1 2; do
        echo "Echo( Evaluate( ($(dyn assigned $i)) - ($(dyn torque $i)), $vals ) )"
        echo "Echo( Evaluate( ($(dyn assigned $i)) - ($(dyn derived $i)), $vals ) )"
    done
} > check.mg
"$MGC" --echo check.mg > check.out 2> check.err || { echo "FAIL: check script"; cat check.err; exit 1; }
grep -- '^-> ' check.out | sed 's/.* = //' | awk '
    { v = $1 + 0; if (v < 0) v = -v; if (NR % 2) { if (v > same) same = v } else if (v > diff) diff = v }
    END { printf "assigned alf vs torque: largest |difference| %.3e (limit 1e-9); vs derived alf: %.3e (must be > 1e-3)\n", same, diff
          exit !(NR == 4 && same < 1e-9 && diff > 1e-3) }' || exit 1
# the program runs with the assigned alf
./reset > out.txt || { echo "FAIL: ./reset"; exit 1; }
