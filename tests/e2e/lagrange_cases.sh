#!/bin/sh
# Lagrange's method in the cases its first version got wrong, each against Kane's method for
# the same system (the script with GetDynamicsKane and the potential's forces added instead):
#   gear: two rods geared by a configuration constraint (SolveDt(q2 - 3*q1, q2)), gravity only
#         in U = GetForceGravityPotentialEnergy, whose q2 must become 3*q1 before D(U, q1)
#   work: an integrated auxiliary, Wd' = c*phi'^2 (dissipated work), which is not a motion
#         constraint although its rate is defined in phi'
# The tables agree within 1e-6 of each column's largest value, and the gear's also with the
# closed form at t = 0.01 s: (I_A + 9 I_B) q1'' = -mA g La/2 cos(q1) - 3 mB g Lb/2 cos(q2).
set -u
fail=0
same() {   # a.1 b.1
    paste "$1" "$2" | tail -n +6 | awk -v a="$1" -v b="$2" '
        { n = NF / 2; for (i = 1; i <= n; i++) { d = $i - $(i + n); d = d < 0 ? -d : d; if (d > e[i]) e[i] = d
                                                 v = $i < 0 ? -$i : $i; if (v > s[i]) s[i] = v } rows++ }
        END { for (i = 1; i <= n; i++) { r = e[i] / (s[i] > 0 ? s[i] : 1); if (r > w) w = r }
              printf "%s against %s: %d rows, largest difference %.2e of a column maximum (limit 1e-6)\n", a, b, rows, w
              exit !(rows > 10 && w <= 1e-6) }'
}
cat > gear_lag.mg <<'MG'
% two rods geared together: q2 = 3*q1 (configuration constraint by SolveDt), Lagrange with U
NewtonianFrame N
RigidBody      A, B
Constant       La = 1 m, Lb = 0.5 m, g = 9.81 m/s^2
A.SetMassInertia( mA = 2 kg, 0, mA*La^2/12, mA*La^2/12 )
B.SetMassInertia( mB = 1 kg, 0, mB*Lb^2/12, mB*Lb^2/12 )
Variable       q1'', q2''
A.RotateZ( N, q1 )
B.RotateZ( N, q2 )
Ao.Translate( No, 0> )
Acm.Translate( Ao, La/2*Ax> )
Bo.Translate( No, 2*La*Nx> )
Bcm.Translate( Bo, Lb/2*Bx> )
Gear = q2 - 3*q1
SolveDt( Gear, q2 )
U = System.GetForceGravityPotentialEnergy( -g*Ny>, No )
Lag = System.GetDynamicsLagrange( SystemPotential = U )
Solve( Lag, q1'' )
Input  q1 = 30 deg, q1' = 0 rad/s
Input  tFinal = 2 s, tStep = 0.01 s
Output t s, q1 deg, q2 deg, q1'' rad/s^2
ODE()  gear_lag
MG
cat > work_lag.mg <<'MG'
% a damped pendulum with an integrated dissipated energy, defined before GetDynamicsLagrange
NewtonianFrame N
RigidFrame     A
Particle       Q
Q.SetMass( m = 1 kg )
Constant       L = 1 m, g = 9.81 m/s^2, c = 0.2 N*m*s/rad
Variable       phi'', Wd'
A.RotateZ( N, phi )
Q.Translate( No, L*Ax> )
A.AddTorque( N, -c*phi'*Nz> )
Wd' = c*phi'^2
System.AddForceGravity( -g*Ny> )
Lag = System.GetDynamicsLagrange()
Solve( Lag, phi'' )
Input  phi = 30 deg, phi' = 0 rad/s, Wd = 0 J
Input  tFinal = 2 s, tStep = 0.1 s
Output t s, phi deg, Wd J
ODE()  work_lag
MG
sed -e 's/^U = System.GetForceGravityPotentialEnergy( -g\*Ny>, No )$/System.AddForceGravity( -g*Ny> )/' \
    -e 's/GetDynamicsLagrange( SystemPotential = U )/GetDynamicsKane()/' -e 's/gear_lag$/gear_kane/' gear_lag.mg > gear_kane.mg
sed -e 's/GetDynamicsLagrange()/GetDynamicsKane()/' -e 's/work_lag$/work_kane/' work_lag.mg > work_kane.mg
for p in gear_lag gear_kane work_lag work_kane; do
    "$MGC" "$p.mg" && ./"$p" -q --no-plot || { echo "FAIL: $p"; fail=1; }
done
same gear_lag.1 gear_kane.1 || fail=1
same work_lag.1 work_kane.1 || fail=1
sed -n 7p gear_lag.1 | awk '{ pi = 3.14159265358979; q1 = $2 * pi / 180; q2 = $3 * pi / 180
    I = 2 * 1 / 3 + 9 * 1 * 0.25 / 3; a = (-2 * 9.81 * 0.5 * cos(q1) - 3 * 1 * 9.81 * 0.25 * cos(q2)) / I
    d = $4 - a; d = d < 0 ? -d : d
    printf "gear at t = %s: q1\047\047 = %s, closed form %.6e\n", $1, $4, a; exit !(d < 1e-5 * (a < 0 ? -a : a)) }' || fail=1
exit $fail
