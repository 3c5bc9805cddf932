#!/bin/sh
# Generalized forces and statics (language.md 5.1, 7.1, 7.2), each against physics:
#   power:   for a system whose constraints do not depend on t (a 3D arm, a slider, a wheel rolling
#            by x' = R*phi', springs, dampers linear and with rate exponents, torque dampers, a pair
#            force), Sum Fr*ur over the independent speeds equals System.GetPower(): the column
#            Res = Sum Fr*ur - GetPower is within 1e-12 W at every row of runs from 4 random
#            states (--set), with |GetPower| up to tens of W
#   effective: GetGeneralizedEffectiveForce of a double pendulum of two rods equals its closed
#            form (written by hand) to 1e-12 of its largest value, and Kane = Fe - Fr exactly
#   statics: inputs/linkage_statics.mg's holding torques (GetStaticsKane, then Solve) equal the
#            closed form to 1e-12 of their largest value over a sweep of poses, and so do those of
#            GetStaticsLagrange and of the moment form System(B, P).GetStatics(Bo); and the
#            script's own EvaluateAtInput values at one pose, to their 7 printed digits
#   massless: a link A without mass (a RigidFrame) driven by a torque, carrying a rod B: at Kane's
#            accelerations, Dot(System( A, B ).GetDynamics( No ), Nz>) and Dot(B.GetDynamics(Bo), Nz>)
#            are within 1e-12 of the size of the inertia terms (A adds no inertia, only what acts
#            on it), and A.GetDynamics( No ) + B.GetDynamics( No ) is the set's to the last bit
set -u
. "$(dirname "$0")/lib/common.sh"
# colmax FILE COLUMN...: the largest |value| of each column, one line
colmax() {
    f=$1; shift
    tail -n +6 "$f" | awk -v cols="$*" 'BEGIN { n = split(cols, c, " ") }
        { for (i = 1; i <= n; i++) { v = $(c[i]); v = v < 0 ? -v : v; if (v > m[i]) m[i] = v }; rows++ }
        END { if (!rows) { print "no rows"; exit 1 }; for (i = 1; i <= n; i++) printf "%s%.3e", (i > 1 ? " " : ""), m[i]; print "" }'
}

cat > power.mg <<'MG'
% generalized active forces against the power: a 3D arm (A about Nz, B about Ay), a slider Q
% on B, a wheel W rolling on Nx (x' = R*phi', a motion constraint without t), springs,
% dampers (linear, with rate exponents), torque dampers, a torsion spring, a pair force
NewtonianFrame N
RigidBody A, B, W
Particle  Q
Constant  LA = 0.7 m, LB = 0.5 m, R = 0.2 m, k = 30 N/m, kt = 4 N*m/rad, g = 9.81 m/s^2
Constant  c = 0.4 N*m*s/rad, b = 0.3 N*s/m, d = 0.1 m, T0 = 0.3 N*m, F0 = 0.5 N, w = 2 rad/s
Variable  qA'', qB'', x'', phi'', s''
A.SetMassInertia( mA = 1.2 kg, 0.01 kg*m^2, 0.05 kg*m^2, 0.06 kg*m^2 )
B.SetMassInertia( mB = 0.8 kg, 0.02 kg*m^2, 0.03 kg*m^2, 0.04 kg*m^2 )
W.SetMassInertia( mW = 0.5 kg, 0.01 kg*m^2, 0.01 kg*m^2, 0.02 kg*m^2 )
Q.SetMass( mQ = 0.3 kg )
A.RotateZ( N, qA )
B.RotateY( A, qB )
W.RotateNegativeZ( N, phi )
Acm.Translate( No, LA/2*Ax> )
Bo.Translate( No, LA*Ax> )
Bcm.Translate( Bo, LB/2*Bx> )
Q.Translate( Bo, s*Bx> + d*Bz> )
Wcm.Translate( No, x*Nx> + R*Ny> )
Roll = x' - R*phi'
SolveDt( Roll, x' )
SetGeneralizedSpeed( qA', qB', phi', s' )
System.AddForceGravity( -g*Ny> )
Q.AddForceSpring( Bo, k, 0.1 m )
Q.AddForceDamper( Bo, 0.2 N*s^(3/2)/m^(3/2), 1.5 )
Q.AddForceDamper( No, b )
Wcm.AddForceSpring( Acm, k )
Wcm.AddForceDamper( Bcm, 0.1 N*s^3/m^3, 3 )
B.AddTorqueDamper( A, c )
A.AddTorqueDamper( N, 0.05 N*m*s^2, 2 )
W.AddTorqueDamper( B, 0.02 N*m*s^(1/2), 0.5 )
B.AddTorque( A, -kt*qB*Ay> )
A.AddTorque( T0*cos(w*t)*Nz> )
Q.AddForce( Acm, F0*sin(w*t)*Nz> )
Fr = System.GetGeneralizedForce()
Kane = System.GetDynamicsKane()
Solve( Kane, qA'', qB'', phi'', s'' )
Power = System.GetPower()
Res = Fr[1]*qA' + Fr[2]*qB' + Fr[3]*phi' + Fr[4]*s' - Power
Input  qA = 0.3 rad, qB = 0.2 rad, phi = 0 rad, x = 0 m, s = 0.4 m
Input  qA' = 1 rad/s, qB' = -1 rad/s, phi' = 2 rad/s, s' = 0.5 m/s
Input  tFinal = 1 s, tStep = 0.01 s
Output t s, Power W, Res W
ODE()  power
MG
"$mgc" power.mg || { echo "FAIL: power.mg"; exit 1; }
for seed in 1 2 3 4; do
    set -- $(awk -v s=$seed 'BEGIN { srand(s); printf "qA=%.6f qB=%.6f s=%.6f qA'"'"'=%.6f qB'"'"'=%.6f phi'"'"'=%.6f s'"'"'=%.6f",
        6*rand()-3, 6*rand()-3, rand(), 8*rand()-4, 8*rand()-4, 8*rand()-4, 4*rand()-2 }')
    args=""; for a in "$@"; do args="$args --set $a"; done
    # shellcheck disable=SC2086
    ./power -q --no-plot --out "run$seed" $args || { echo "FAIL: power run $seed"; fail=1; continue; }
    m=$(colmax "run$seed/power.1" 2 3)
    echo "power, random state $seed ($*): largest |GetPower| and |Sum Fr*ur - GetPower| (W): $m (limit 1e-12)"
    check "Sum Fr*ur = GetPower, state $seed" awk -v m="$m" 'BEGIN { split(m, v, " "); exit !(v[1] > 1 && v[2] <= 1e-12) }'
done

cat > dp.mg <<'MG'
% a double pendulum of two rods (absolute angles q1, q2): its generalized effective forces
NewtonianFrame N
RigidBody A, B
Constant  L1 = 0.9 m, a1 = 0.4 m, b2 = 0.35 m, g = 9.81 m/s^2
Variable  q1'', q2''
A.SetMassInertia( mA = 1.3 kg, 0, 0, IA = 0.11 kg*m^2 )
B.SetMassInertia( mB = 0.7 kg, 0, 0, IB = 0.05 kg*m^2 )
A.RotateZ( N, q1 )
B.RotateZ( N, q2 )
Acm.Translate( No, a1*Ax> )
Bo.Translate( No, L1*Ax> )
Bcm.Translate( Bo, b2*Bx> )
System.AddForceGravity( -g*Ny> )
Fe = System.GetGeneralizedEffectiveForce()
Fr = System.GetGeneralizedForce()
Kane = System.GetDynamicsKane()
Chk = Kane - (Fe - Fr)
Solve( Kane, q1'', q2'' )
% the closed form, by hand
C1 = (IA + mA*a1^2 + mB*L1^2)*q1'' + mB*L1*b2*(cos(q2-q1)*q2'' - sin(q2-q1)*q2'^2)
C2 = (IB + mB*b2^2)*q2'' + mB*L1*b2*(cos(q2-q1)*q1'' + sin(q2-q1)*q1'^2)
Input  q1 = 40 deg, q2 = -70 deg, q1' = 1.5 rad/s, q2' = -2 rad/s
Input  tFinal = 2 s, tStep = 0.01 s
Output t s, C1 N*m, C2 N*m, Fe[1] - C1, Fe[2] - C2
ODE()  dp
MG
"$mgc" --echo dp.mg > dp.echo && ./dp -q --no-plot || { echo "FAIL: dp.mg"; exit 1; }
check "Kane = GetGeneralizedEffectiveForce - GetGeneralizedForce, element by element" grep -q '^-> ([0-9]*) Chk = \[0;  0\]$' dp.echo
m=$(colmax dp.1 2 3 4 5)
echo "double pendulum: largest |closed form| (N*m): $(echo "$m" | cut -d' ' -f1,2), largest |Fe - closed form|: $(echo "$m" | cut -d' ' -f3,4)"
check "GetGeneralizedEffectiveForce = closed form to 1e-12 of its largest value" \
    awk -v m="$m" 'BEGIN { split(m, v, " "); s = v[1] > v[2] ? v[1] : v[2]; exit !(s > 1 && v[3] <= 1e-12 * s && v[4] <= 1e-12 * s) }'

# the linkage: its holding torques over a sweep of poses (qA'' = qB'' = 0 after statics: the pose
# moves at constant rates), by Kane's statics (the script's own lines), and by Lagrange's statics
# and the moment form, formed before the script's Solve while TA and TB are free and written in
# TAL, TBL and TBM
cat > extra.mg <<'MG'
ZL = System.GetStaticsLagrange()
ZM = Dot( System( B, P ).GetStatics( Bo ), Nz> )
Variable  TAL, TBL, TBM
ZL2 = Evaluate( ZL, TA = TAL, TB = TBL )
ZM2 = Evaluate( ZM, TB = TBM )
MG
cat > sweep.mg <<'MG'
Solve( ZL2, TAL, TBL )
Solve( ZM2, TBM )
% the closed form: TB holds B and P about the elbow, TA all three about the shoulder
CB = g*LB*cos(qA + qB)*(mB/2 + mP)
CA = g*LA*cos(qA)*(mA/2 + mB + mP) + CB
qA'' = 0
qB'' = 0
Input  qA = -100 deg, qB = 20 deg, qA' = 1.1 rad/s, qB' = -2.3 rad/s
Input  tFinal = 3 s, tStep = 0.01 s
Output t s, CA N*m, CB N*m, TA - CA, TB - CB, TAL - CA, TBL - CB, TBM - CB
ODE()  link
MG
awk '/^Solve\( Zero, TA, TB \)/ { while ((getline l < "extra.mg") > 0) print l; print; found = 1; exit } { print }
     END { exit !found }' "$top/inputs/linkage_statics.mg" > link.mg ||
    { echo "FAIL: inputs/linkage_statics.mg has no Solve( Zero, TA, TB )"; exit 1; }
cat sweep.mg >> link.mg
# the script itself: its EvaluateAtInput values at qA = 30 deg, qB = -45 deg, to their 7 digits
"$mgc" --echo --no-build "$top/inputs/linkage_statics.mg" > ls.echo || { echo "FAIL: inputs/linkage_statics.mg"; exit 1; }
v=$(awk '/^-> \([0-9]+\) T[AB]num = / { printf "%s ", $5 }' ls.echo)
echo "inputs/linkage_statics.mg: TAnum, TBnum = $v(N*m)"
check "linkage_statics.mg's EvaluateAtInput values = closed form to 7 digits" awk -v v="$v" 'BEGIN { n = split(v, x, " ")
    g = 9.81; LA = 0.6; LB = 0.45; mA = 2; mB = 1.5; mP = 0.8; pi = atan2(0, -1); qA = pi/6; qB = -pi/4
    TB = g*LB*cos(qA + qB)*(mB/2 + mP); TA = g*LA*cos(qA)*(mA/2 + mB + mP) + TB
    exit !(n == 2 && (x[1] - TA)^2 <= (5e-7*TA)^2 && (x[2] - TB)^2 <= (5e-7*TB)^2) }'
"$mgc" link.mg && ./link -q --no-plot || { echo "FAIL: link.mg"; exit 1; }
m=$(colmax link.1 2 3 4 5 6 7 8)
echo "linkage: largest |closed form| TA, TB (N*m): $(echo "$m" | cut -d' ' -f1,2)"
echo "         largest |difference| Kane TA, TB; Lagrange TA, TB; moment form TB: $(echo "$m" | cut -d' ' -f3-)"
check "holding torques of GetStaticsKane, GetStaticsLagrange, GetStatics(Bo) = closed form to 1e-12" \
    awk -v m="$m" 'BEGIN { n = split(m, v, " "); s = v[1] > v[2] ? v[1] : v[2]; ok = s > 1
        for (i = 3; i <= n; i++) ok = ok && v[i] <= 1e-12 * s; exit !ok }'

cat > ml.mg <<'MG'
% a massless link A (a RigidFrame) driven by a torque at No, carrying a rod B pinned at its end:
% GetDynamics of sets holding A against Kane's equations
NewtonianFrame N
RigidFrame A
RigidBody  B
Variable   qA'', qB''
Constant   L = 0.6 m, b = 0.4 m, g = 9.81 m/s^2, TA = 2 N*m, kB = 3 N*m/rad
B.SetMassInertia( mB = 1.5 kg, 0, 0, IB = 0.08 kg*m^2 )
A.RotateZ( N, qA )
B.RotateZ( A, qB )
Bo.Translate( No, L*Ax> )
Bcm.Translate( Bo, b*Bx> )
A.AddTorque( N, TA*Nz> )
B.AddTorque( A, -kB*qB*Nz> )
System.AddForceGravity( -g*Ny> )
Kane = System.GetDynamicsKane()
Solve( Kane, qA'', qB'' )
% formed after Solve: at Kane's accelerations
DA = Dot( System( A, B ).GetDynamics( No ), Nz> )
DB = Dot( B.GetDynamics( Bo ), Nz> )
DS = Dot( A.GetDynamics( No ) + B.GetDynamics( No ), Nz> )
Input  qA = 20 deg, qB = -50 deg, qA' = 1 rad/s, qB' = 0 rad/s
Input  tFinal = 2 s, tStep = 0.01 s
Output t s, mB*L*b*qA'' N*m, IB*qB'' N*m, DA N*m, DB N*m, DS - DA N*m
ODE()  ml
MG
"$mgc" ml.mg && ./ml -q --no-plot || { echo "FAIL: ml.mg"; exit 1; }
m=$(colmax ml.1 2 3 4 5 6)
echo "massless link: largest inertia terms (N*m): $(echo "$m" | cut -d' ' -f1,2); largest |System(A, B).GetDynamics(No)|, |B.GetDynamics(Bo)|, |sum - set| along Nz>: $(echo "$m" | cut -d' ' -f3-)"
check "GetDynamics with a massless frame = Kane's equations to 1e-12 of the inertia terms" \
    awk -v m="$m" 'BEGIN { split(m, v, " "); s = v[1] > v[2] ? v[1] : v[2]; exit !(s > 1 && v[3] <= 1e-12 * s && v[4] <= 1e-12 * s && v[5] == 0) }'
exit $fail
