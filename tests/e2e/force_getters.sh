#!/bin/sh
# Forces and their getters (language.md 5.1, 7.8), against physics, in one model: a body A
# turning about Nz at No, a body B turning about Ax in A, a particle Q in the plane z = 0 on two
# springs (from No, and from Bcm with a natural length), a damper Q-Bcm with rate exponent 2, a
# linear torque damper B-A, a torque damper A-N with rate exponent 1.5, gravity.
#   echo:   the value of each force statement is the force it added (not the resultant, and no
#           Force_ response); Q.GetNetForce(Bcm) is the springs' and dampers' forces between Q and
#           Bcm alone, B.GetResultantForce(Q) its opposite; B.GetNetTorque(A) the torque damper,
#           A.GetResultantTorque(B) its opposite; the two names of each getter give one quantity
#   energy: KE + GetForceSpringPotentialEnergy (both springs) + gravity's + the work the dampers
#           dissipated (Wd' = -their power) stays constant within 1e-9 of the largest KE
#           (absError = relError = 1e-12): the springs' energy and the dampers' laws together
#   Newton: Q.GetResultantForce() - Dt(Q.GetTranslationalMomentum(), N) along Nx>, Ny> (Nz> has
#           the plane's reaction), and Euler about No along Nz>: System.GetMomentOfForces(No) -
#           Dt(System.GetAngularMomentum(No), N), within 1e-12 of the largest moment; the latter
#           needs the moment of the damper pair Q-Bcm, which is not along the line QBcm
set -u
. "$(dirname "$0")/lib/common.sh"
cat > fg.mg <<'MG'
% a 3D pendulum B on a spherical-ish chain: A about Nz, B about Ax; a particle Q on a spring from
% No and from Bcm; gravity, dampers with rate exponents, a torque damper; Newton's and Euler's laws
NewtonianFrame N
RigidBody A, B
Particle  Q
Constant  L = 0.8 m, k = 25 N/m, g = 9.81 m/s^2, c = 0.3 N*m*s/rad, b = 0.2 N*s/m, Ln = 0.3 m
Variable  qA'', qB'', x'', y''
A.SetMassInertia( mA = 1 kg, 0.02 kg*m^2, 0.03 kg*m^2, 0.04 kg*m^2 )
B.SetMassInertia( mB = 2 kg, 0.05 kg*m^2, 0.06 kg*m^2, 0.07 kg*m^2 )
Q.SetMass( mQ = 0.4 kg )
A.RotateZ( N, qA )
B.RotateX( A, qB )
Acm.Translate( No, 0> )
Bcm.Translate( No, -L*By> )
Q.Translate( No, x*Nx> + y*Ny> )
Fs> = Q.AddForceSpring( No, k )
Fl> = Q.AddForceSpring( Bcm, k, Ln )
Fd> = Q.AddForceDamper( Bcm, 0.1 N*s^2/m^2, 2 )
Td> = B.AddTorqueDamper( A, c )
Tn> = A.AddTorqueDamper( N, 0.05 N*m*s^(3/2), 1.5 )
Gr> = System.AddForceGravity( -g*Ny> )
RQ> = Q.GetResultantForce()
RQB> = Q.GetNetForce( Bcm )
RBQ> = B.GetResultantForce( Q )
TB> = B.GetResultantTorque()
TBA> = B.GetNetTorque( A )
TAB> = A.GetResultantTorque( B )
p> = System.GetTranslationalMomentum()
p2> = System.GetLinearMomentum()
H> = System.GetAngularMomentum( No )
RS> = System.GetNetForce()
MS> = System.GetMomentOfForces( No )
MS2> = System.GetResultantMoment( No )
TS> = System.GetNetTorque()
U = Q.GetForceSpringPotentialEnergy( No, k ) + Q.GetForceSpringPotentialEnergy( Bcm, k, Ln )
Ug = System.GetForceGravityPotentialEnergy( -g*Ny>, No )
KE = System.GetKineticEnergy()
ChkP> = RQB> - Fl> - Fd>
ChkS> = RBQ> + RQB>
ChkT> = TBA> - Td>
ChkA> = TAB> + Td>
ChkM> = MS> - MS2>
ChkL> = p> - p2>
ChkR> = System.GetResultantForce() - RS>
ChkU> = TS> - Tn>
Variable  Wd'
Kane = System.GetDynamicsKane()
Solve( Kane, qA'', qB'', x'', y'' )
Wd' = -Dot( Fd>, Q.GetVelocity(N) - Bcm.GetVelocity(N) ) - Dot( Td>, B.GetAngularVelocity(A) ) - Dot( Tn>, A.GetAngularVelocity(N) )
Input  qA = 0.4 rad, qB = 0.9 rad, x = 0.5 m, y = -0.2 m, qA' = 2 rad/s, qB' = -1 rad/s, x' = 0.3 m/s, y' = 1 m/s, Wd = 0 J
Input  tFinal = 2 s, tStep = 0.01 s, absError = 1e-12, relError = 1e-12
Energy = KE + U + Ug + Wd
Constant  E0 J                               % the energy at the start
Input  E0 = EvaluateToNumber( Energy )
N1> = RQ> - Dt( Q.GetTranslationalMomentum(), N )
E1> = MS> - Dt( H>, N )
Output t s, Energy - E0 J, KE J, Dot(N1>, Nx>) N, Dot(N1>, Ny>) N, Dot(E1>, Nz>) N*m, Dot(MS>, Nz>) N*m
ODE()  fg
MG
"$mgc" --echo fg.mg > fg.echo && ./fg -q --no-plot || { echo "FAIL: fg.mg"; exit 1; }
for c in P S T A M L R U; do
    check "Chk$c> = 0>" grep -q "^-> ([0-9]*) Chk$c> = 0>\$" fg.echo
done
check "Fs> = Q.AddForceSpring( No, k ) is the force it added" grep -q '^-> ([0-9]*) Fs> = -k\*x\*Nx> - k\*y\*Ny>$' fg.echo
check "Td> = B.AddTorqueDamper( A, c ) is -c*w_B_A>" grep -q "^-> ([0-9]*) Td> = -c\*qB'\*Bx>\$" fg.echo
check "a force statement as a value prints no Force_ or Torque_ response" sh -c '! grep -q "^-> ([0-9]*) \(Force\|Torque\)_" fg.echo'
check "the rate exponent 1.5: -c*|w|^0.5*w>, regular at w = 0" grep -q "^-> ([0-9]*) Tn> = -0.05\*qA'\*(qA'^2+1E-100)^(0.25)\*Az>\$" fg.echo
tail -n +6 fg.1 | awk '
    function abs(x) { return x < 0 ? -x : x }
    { d = abs($2); if (d > de) de = d; if ($3 > mk) mk = $3
      for (i = 4; i <= 6; i++) if (abs($i) > m[i]) m[i] = abs($i); if (abs($7) > mm) mm = abs($7); n++ }
    END { printf "%d rows: largest |E - E0| %.3e J of a largest KE %.4f J (limit 1e-9 of it)\n", n, de, mk
          printf "Newton on Q along Nx>, Ny>: %.3e N, %.3e N; Euler about No along Nz>: %.3e N*m of a largest moment %.4f N*m (limit 1e-12 of it)\n", m[4], m[5], m[6], mm
          exit !(n == 201 && de <= 1e-9 * mk && m[4] <= 1e-12 * mm && m[5] <= 1e-12 * mm && m[6] <= 1e-12 * mm) }' ||
    { echo "FAIL: energy, Newton or Euler"; fail=1; }
exit $fail
