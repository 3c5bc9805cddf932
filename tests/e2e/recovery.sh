#!/bin/sh
# tests/e2e/recovery.sh - the recovery rule (docs/design.md, error policy; issue 16): every
# command that reads a position, velocity, angular velocity, mass, force or expression from an
# earlier statement copes with that statement having failed: it reports the missing value once
# or stays silent because it was reported, and never crashes. One script per family of
# consumers: springs (the issue's script, which crashed with SIGSEGV), dampers, forces and
# torques at a point or body whose velocity is unknown, getters, Kane and Lagrange with a
# failed body. Each must give exactly the diagnostics listed (first lines), exit 1.
set -u
. "$(dirname "$0")/lib/common.sh"
mkdir -p recovery && cd recovery || exit 1
expect() {  # expect NAME: NAME.mg gives exactly the diagnostics of NAME.want, exit 1, no C file
    "$mgc" --no-build "$1.mg" >out.txt 2>err.txt
    rc=$?
    grep -E '^[^ ]*: (error|warning|note): ' err.txt >got.txt
    if [ $rc -eq 1 ] && cmp -s got.txt "$1.want" && [ ! -f "$1.c" ]; then
        echo "ok   $1: $(wc -l <"$1.want") diagnostics, exit 1"
    else
        echo "FAIL $1: exit $rc (want 1)"; diff "$1.want" got.txt | sed 's/^/     /'; fail=1
    fi
}

# springs: the issue's script; B is not oriented, so Q's velocity and p_No_Q>'s length are not
# known: the Translate reports B's angular velocity, the spring is silent (it crashed)
cat > spring.mg <<'EOF2'
NewtonianFrame N
RigidFrame A, B
Particle P, Q
Constant lA = 1 m, lB = 1 m, k = 10 N/m
Variable q1'', q2''
P.SetMass(mP = 1 kg)
Q.SetMass(mQ = 1 kg)
A.RotateZ(N, q1)
B.RotateZ(A q2)
P.Translate(No, lA*Ax>)
Q.Translate(P, lB*Bx>)
Q.AddForceSpring(No, k, lA)
EOF2
cat > spring.want <<'EOF2'
spring.mg:9:3: error: RotateZ expects a frame and an angle
spring.mg:11:3: error: angular velocity of 'B' in 'N' is not known
EOF2
expect spring

# every family after the same failure: springs, a damper, a force and a torque, the getters of
# points, frames and System, Kane, Lagrange and Solve all read B's orientation, Q's velocity or
# position: all silent after the two reports
cat > consumers.mg <<'EOF2'
NewtonianFrame N
RigidFrame A, B
Particle P, Q
Constant lA = 1 m, lB = 1 m, k = 10 N/m, b = 2 N*s/m
Variable q1'', q2''
P.SetMass(mP = 1 kg)
Q.SetMass(mQ = 1 kg)
A.RotateZ(N, q1)
B.RotateZ(A q2)
P.Translate(No, lA*Ax>)
Q.Translate(P, lB*Bx>)
Q.AddForceSpring(No, k, lA)
Q.AddForceSpring(P, k)
Q.AddForceDamper(No, b)
Q.AddForce(P, -k*lA*Bx>)
B.AddTorque(A, -k*lA*lB*Bz>)
v> = Q.GetVelocity(N)
s = Q.GetSpeed(N)
d = Q.GetDistance(No)
w> = B.GetAngularVelocity(N)
KE = System.GetKineticEnergy()
H> = System.GetAngularMomentum(No)
Pw = System.GetPower()
F> = Q.GetResultantForce()
M> = System.GetResultantMoment(No)
SetGeneralizedSpeed(q1', q2')
Kane = System.GetDynamicsKane()
Lag = System.GetDynamicsLagrange()
Solve(Kane, q1'', q2'')
Input q1 = 0.1, q2 = 0.2, q1' = 0, q2' = 0, tFinal = 1
Output t, q1
ODE() consumers
EOF2
cat > consumers.want <<'EOF2'
consumers.mg:9:3: error: RotateZ expects a frame and an angle
consumers.mg:11:3: error: angular velocity of 'B' in 'N' is not known
EOF2
expect consumers

# dampers and springs at a point whose velocity is unknown: O is never located, so Q.Translate
# reports O's velocity; the dampers (Q's velocity) and Kane are silent; the spring from P needs
# p_P_Q>, which is not known either (Q's chain ends at O, P's at No): reported once
cat > damper.mg <<'EOF2'
NewtonianFrame N
Particle P, Q
Point O
Constant b = 2 N*s/m, k = 1 N/m, L = 1 m
Variable x''
P.SetMass(m = 1 kg)
Q.SetMass(m2 = 1 kg)
P.Translate(No, x*Nx>)
Q.Translate(O, L*Ny>)
Q.AddForceDamper(P, b)
P.AddForceDamper(Q, b)
Q.AddForceSpring(P, k, L)
Q.AddForceSpring(No, k)
SetGeneralizedSpeed(x')
Kane = System.GetDynamicsKane()
Solve(Kane, x'')
Input x = 0.1 m, x' = 0, tFinal = 1 s
ODE() damper
EOF2
cat > damper.want <<'EOF2'
damper.mg:9:13: error: velocity of 'O' in 'N' is not known; use O.Translate(...) or O.SetVelocity(...)
damper.mg:12:3: error: position of 'Q' from 'P' is not known
EOF2
expect damper

# forces and torques on a body whose rotation failed: P's velocity and B's angular velocity are
# not known; the forces, torques, gravity and Kane's generalized forces are silent
cat > forces.mg <<'EOF2'
NewtonianFrame N
RigidBody B
Particle P
Variable q''
Constant g = 9.81 m/s^2, c = 0.1 N*m*s, L = 1 m
B.SetMassInertia(mB = 1 kg, 1 kg*m^2, 1 kg*m^2, 1 kg*m^2)
P.SetMass(m = 1 kg)
B.RotateZ(N q)
Bcm.Translate(No, 0>)
P.Translate(Bcm, L*Bx>)
P.AddForce(-m*g*Ny>)
P.AddForce(Bcm, -m*g*Bx>)
B.AddTorque(-c*q'*Bz>)
B.AddTorque(N, -c*q'*Nz>)
System.AddForceGravity(-g*Ny>)
SetGeneralizedSpeed(q')
Kane = System.GetDynamicsKane()
Solve(Kane, q'')
Input q = 0.1, q' = 0, tFinal = 1
ODE() forces
EOF2
cat > forces.want <<'EOF2'
forces.mg:8:3: error: RotateZ expects a frame and an angle
forces.mg:10:3: error: angular velocity of 'B' in 'N' is not known
EOF2
expect forces

# getters after failed statements: SetMass with a syntax error, RotateZ without an angle, P
# located from a point with no velocity: every getter reports what is missing once at most (the
# first velocity, position and mass), then stays silent
cat > getters.mg <<'EOF2'
NewtonianFrame N
RigidBody B
Particle P, Q
Point O
Variable q'', x''; Constant g = 9.8 m/s^2
P.SetMass(m = 1 kg q)
Q.SetMass(mQ = 1 kg)
B.SetMassInertia(mB = 1 kg, 1 kg*m^2, 1 kg*m^2, 1 kg*m^2)
B.RotateZ(N, )
Bcm.Translate(No, 0>)
P.Translate(O, x*Bx>)
Q.Translate(Bcm, x*Bx>)
v> = P.GetVelocity(N)
a> = P.GetAcceleration(N)
s = P.GetSpeed(N)
d = P.GetDistance(No)
d2 = Q.GetDistanceSquared(No)
p> = P.GetPosition(No)
w> = B.GetAngularVelocity(N)
al> = B.GetAngularAcceleration(N)
sw = B.GetAngularSpeed(N)
vQ> = Q.GetVelocity(N)
M = System.GetMass()
KE = System.GetKineticEnergy()
L> = System.GetLinearMomentum()
H> = System.GetAngularMomentum(No)
Pw = System.GetPower()
F> = System.GetResultantForce()
Mo> = System.GetResultantMoment(No)
cm> = System.GetCmPosition(No)
PE = System.GetForceGravityPotentialEnergy(-g*Ny>, No)
Z> = System.GetDynamics()
Zo> = System.GetDynamics(No)
vp> = P.GetPartialVelocity(N, x')
wp> = B.GetPartialAngularVelocity(N, q')
EOF2
cat > getters.want <<'EOF2'
getters.mg:6:20: error: unexpected 'q'
getters.mg:9:14: error: unexpected ')'
getters.mg:11:13: error: velocity of 'O' in 'N' is not known; use O.Translate(...) or O.SetVelocity(...)
getters.mg:12:3: error: angular velocity of 'B' in 'N' is not known
getters.mg:16:5: error: position of 'P' from 'No' is not known
getters.mg:23:12: error: 'P' has no mass; use P.SetMass(...) first
EOF2
expect getters

# Kane and Lagrange with a failed body: B's SetMass and RotateZ fail; Bcm.Translate reports B's
# angular velocity and AddForceGravity B's missing mass, once; Kane, the potential energy,
# Lagrange and Solve are silent
cat > lagrange.mg <<'EOF2'
NewtonianFrame N
RigidBody A, B
Variable q1'', q2''
Constant L = 1 m, g = 9.81 m/s^2, IA = 1 kg*m^2
A.SetMass(mA = 1 kg)
A.SetInertia(Acm, IA, IA, IA)
B.SetMass(mB = )
B.SetInertia(Bcm, 1 kg*m^2, 1 kg*m^2, 1 kg*m^2)
A.RotateZ(N, q1)
B.RotateZ(A, q2 q1)
Acm.Translate(No, L*Ax>)
Bcm.Translate(Acm, L*Bx>)
System.AddForceGravity(-g*Ny>)
SetGeneralizedSpeed(q1', q2')
Kane = System.GetDynamicsKane()
U = System.GetForceGravityPotentialEnergy(-g*Ny>, No)
Lag = System.GetDynamicsLagrange(SystemPotential = U)
Solve(Lag, q1'', q2'')
Input q1 = 0.1, q2 = 0.2, q1' = 0, q2' = 0, tFinal = 1
ODE() lagrange
EOF2
cat > lagrange.want <<'EOF2'
lagrange.mg:7:16: error: unexpected ')'
lagrange.mg:10:17: error: a unit may only follow a numeric value
lagrange.mg:12:5: error: angular velocity of 'B' in 'N' is not known
lagrange.mg:13:8: error: 'B' has no mass; use B.SetMass(...) first
EOF2
expect lagrange

exit $fail
