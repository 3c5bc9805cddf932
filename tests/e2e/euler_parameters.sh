#!/bin/sh
# tests/e2e/euler_parameters.sh - Euler parameters and rotations about a unit vector (language.md
# 3.2, issue 23).
# 1. A free rigid body (inertias 1, 2, 3 kg*m^2) spun at 125 rad/s about its axis of largest inertia,
#    with a small wobble (2 and 1 rad/s about the others), 15 s, absError = relError = 1e-12:
#    B is oriented by SetRotationMatrixODE( N, EulerParameters, ... ) (no normalization), and a
#    massless frame D with B's angular velocity measures by BodyXYZ angles.  e0^2+...+e3^2 must
#    stay within 1e-8 of 1, and B_N equal D_N element by element to 1e-7, while D's q2 stays below
#    0.5 rad (far from BodyXYZ's gimbal lock at 90 deg).  Kane's equations use B's inertia in B's
#    basis, so a wrong B_N changes the motion, and a wrong e' (a sign, a factor) parts B from D.
#    SetEulerParameterODE and the synonym Quaternion give the same table, byte for byte.
# 2. B.Rotate( N, u>, q ) for u> = Nx> + 2*Ny> + 2*Nz> (normalized by mgc) equals the Euler
#    parameters cos(q/2), sin(q/2)*u>/3 to 1e-15 at two angles, w_B_N> = q'*u>/3, and
#    SetRotationMatrix( N, Nz>, q ) is RotateZ's matrix.
# 3. Input values whose squares do not add up to 1 give the warning of 3.2.
set -u
. "$(dirname "$0")/lib/common.sh"
cat > ep.mg <<'EOF'
NewtonianFrame N
RigidBody B
RigidFrame D
Variable e0', e1', e2', e3', q1', q2', q3', wx', wy', wz'
B.SetMass( m = 1 kg )
B.SetInertia( Bcm, Ixx = 1 kg*m^2, Iyy = 2 kg*m^2, Izz = 3 kg*m^2 )
Bcm.Translate( No, 0> )
B.SetAngularVelocity( N, wx*Bx> + wy*By> + wz*Bz> )
B.SetRotationMatrixODE( N, EulerParameters, e0, e1, e2, e3 )
D.SetAngularVelocity( N, wx*Dx> + wy*Dy> + wz*Dz> )
D.SetRotationMatrixODE( N, BodyXYZ, q1, q2, q3 )
SetGeneralizedSpeed( wx, wy, wz )
Dynamics = System.GetDynamicsKane()
norm = e0^2 + e1^2 + e2^2 + e3^2 - 1
R = B.GetRotationMatrix( N ) - D.GetRotationMatrix( N )
Input e0 = 1, e1 = 0, e2 = 0, e3 = 0, q1 = 0 rad, q2 = 0 rad, q3 = 0 rad
Input wx = 2 rad/s, wy = 1 rad/s, wz = 125 rad/s
Input tFinal = 15 s, tStep = 0.01 s, absError = 1e-12, relError = 1e-12
Output t s, norm, R[1,1], R[1,2], R[1,3], R[2,1], R[2,2], R[2,3], R[3,1], R[3,2], R[3,3], q2 rad
ODE( Dynamics, wx', wy', wz' ) ep
EOF
sed 's/^B.SetRotationMatrixODE( N, EulerParameters, /B.SetEulerParameterODE( N, /' ep.mg > ep_ode.mg
sed 's/EulerParameters/Quaternion/' ep.mg > ep_q.mg
for f in ep ep_ode ep_q; do
    mkdir $f && mv $f.mg $f/ep.mg
    (cd $f && "$mgc" ep.mg > mgc.out 2> mgc.err && [ ! -s mgc.err ] && ./ep -q) \
        || { echo "FAIL: $f"; cat $f/mgc.err; exit 1; }
done
check "SetEulerParameterODE gives the same table" cmp -s ep/ep.1 ep_ode/ep.1
check "Quaternion gives the same table" cmp -s ep/ep.1 ep_q/ep.1
awk '$1 + 0 == $1 && NF == 12 { n++
        v = $2 < 0 ? -$2 : $2; if (v > norm) norm = v
        for (i = 3; i <= 11; i++) { v = $i < 0 ? -$i : $i; if (v > r) r = v }
        v = $12 < 0 ? -$12 : $12; if (v > q2) q2 = v; t = $1 }
     END { printf "Euler parameters at 125 rad/s for %g s (%d rows): |e0^2+e1^2+e2^2+e3^2 - 1| <= %.3e (limit 1e-8), " \
                  "|B_N - D_N (BodyXYZ)| <= %.3e (limit 1e-7), |q2| <= %.3f rad (limit 0.5)\n", t, n, norm, r, q2
           exit !(n == 1501 && t == 15 && norm < 1e-8 && r < 1e-7 && q2 < 0.5) }' ep/ep.1 || fail=1

cat > ax.mg <<'EOF'
NewtonianFrame N
RigidFrame C, D, E
Variable q''
D.Rotate( N, Nx> + 2*Ny> + 2*Nz>, q )
C.SetRotationMatrix( N, EulerParameters, cos(q/2), sin(q/2)/3, 2*sin(q/2)/3, 2*sin(q/2)/3 )
E.SetRotationMatrix( N, Nz>, q )
M = D.GetRotationMatrix( N ) - C.GetRotationMatrix( N )
Echo( Evaluate( M, q = 0.7 ) )
Echo( Evaluate( M, q = -2.9 ) )
EOF
"$mgc" --echo ax.mg > ax.txt 2> ax.err || { echo "FAIL: mgc ax.mg"; cat ax.err; exit 1; }
check "w_D_N> = q'*u>" grep -qxF -- "-> (6) w_D_N> = q'/3*Nx> + 2*q'/3*Ny> + 2*q'/3*Nz>" ax.txt
check "alf_D_N> = q''*u>" grep -qxF -- "-> (7) alf_D_N> = q''/3*Nx> + 2*q''/3*Ny> + 2*q''/3*Nz>" ax.txt
check "SetRotationMatrix( N, Nz>, q ) is C3(q)" grep -qxF -- "-> (19) E_N = [cos(q), sin(q), 0;  -sin(q), cos(q), 0;  0, 0, 1]" ax.txt
grep -F -- '-> ' ax.txt | grep -F 'Evaluate(M' | sed 's/.* = \[//; s/\]$//; s/;//g; s/,//g' | awk '
    { for (i = 1; i <= NF; i++) { v = $i < 0 ? -$i : $i; if (v > m) m = v; n++ } }
    END { printf "Rotate( N, u>, q ) against the Euler parameters of the same rotation: |difference| <= %.3e over %d elements (limit 1e-15)\n", m, n
          exit !(n == 18 && m < 1e-15) }' || fail=1

cat > warn.mg <<'EOF'
NewtonianFrame N
RigidBody B
Variable e0', e1', e2', e3', w'
B.SetMassInertia( m = 1 kg, 1 kg*m^2, 1 kg*m^2, 1 kg*m^2 )
Bcm.Translate( No, 0> )
B.SetAngularVelocity( N, w*Bz> )
B.SetRotationMatrixODE( N, EulerParameters, e0, e1, e2, e3 )
Input e0 = 1, e1 = 0.1, e2 = 0.1, e3 = 0, w = 1 rad/s, tFinal = 1 s
SetGeneralizedSpeed( w )
Dynamics = System.GetDynamicsKane()
ODE( Dynamics, w' ) warn
EOF
"$mgc" --no-build warn.mg > warn.out 2> warn.err
check "the warning for Input values off the unit sphere" \
    grep -qxF "warn.mg:8:35: warning: the Euler parameters of 'B' have e0^2+e1^2+e2^2+e3^2 = 1.02 at Input" warn.err
[ "$(grep -c ': warning: ' warn.err)" = 1 ] || { echo "FAIL: one warning expected"; cat warn.err; fail=1; }
exit $fail
