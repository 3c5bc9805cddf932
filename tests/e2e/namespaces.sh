#!/bin/sh
# tests/e2e/namespaces.sh - language.md 0.2: objects and quantities are two namespaces, each
# case-insensitive. A script with RigidBody B and Constant b, Point G and Constant g, and the
# object names T and Pi (t and pi are quantities) compiles; where a name is written decides
# which one it means (the exact responses below), and the program runs: the damped pendulum's
# energy at t = 0 is the closed form (m+2*mPi)*g*L*(1-cos(q0)) + 1/2*(IB+(m+4*mPi)*L^2)*q0'^2
# and the damper b makes it decrease.
set -u
cat > ns.mg <<'MG'
NewtonianFrame N
RigidBody B                                   % a rod pinned at No
RigidFrame T                                  % T is an object, t stays the time
Particle Pi                                   % Pi is an object, pi stays 3.14159...
Point G(B)                                    % the rod's tip
Constant b = 0.2 N*m*s/rad, g = 9.8 m/s^2, L = 0.5 m, Omega = 6 rad/s
Variable q''
B.SetMass( m = 1.5 kg )
B.SetInertia( Bcm, IB = 0.02 kg*m^2, IB, IB )
Pi.SetMass( mPi = 0.1 kg )
B.RotateZ( N, q )
T.RotateZ( N, Omega*t + pi )
Bcm.Translate( No, -L*By> )
G.Translate( Bcm, -L*By> )
Pi.Translate( G, 0> )
System.AddForceGravity( -g*Ny> )
B.AddTorque( -b*q'*Bz> )
Energy = System.GetKineticEnergy() + g*Dot( m*p_No_Bcm> + mPi*p_No_Pi>, Ny> ) + (m + 2*mPi)*g*L
Lever = Dot( G.GetPosition(No), Tx> )
Dynamics = System.GetDynamicsKane()
Input q = 0.3 rad, q' = 0.4 rad/s, tFinal = 1 s, tStep = 0.5 s
Output t s, q rad, Energy J
ODE( Dynamics, q'' ) ns
MG
"$MGC" --echo ns.mg > echo.txt 2> err.txt || { echo "FAIL: mgc"; cat err.txt; exit 1; }
[ -s err.txt ] && { echo "FAIL: diagnostics"; cat err.txt; exit 1; }
fail=0
for want in "-> (16) T_N = [cos(pi+t*Omega), sin(pi+t*Omega), 0;  -sin(pi+t*Omega), cos(pi+t*Omega), 0;  0, 0, 1]" \
            "-> (32) Force_Pi> = -g*mPi*Ny>" \
            "-> (33) Force_Bcm> = -g*m*Ny>" \
            "-> (35) Torque_B> = -b*q'*Bz>" \
            "-> (39) Lever = 2*L*(sin(q)*cos(pi+t*Omega)-cos(q)*sin(pi+t*Omega))" \
            "-> (41) Dynamics[1] = b*q' + IB*q'' + L^2*m*q'' + 2*g*L*mPi*sin(q) + g*L*m*sin(q) + 4*L^2*mPi*q''"; do
    grep -qxF -- "$want" echo.txt || { echo "FAIL: no line '$want'"; fail=1; }
done
[ $fail -eq 0 ] || { grep -- '^->' echo.txt; exit 1; }
./ns > out.txt || { echo "FAIL: ./ns"; exit 1; }
awk '!/^ *[-a-zA-Z(%]/ && NF == 3 && $1 == 0 {
        e = (1.5 + 0.2)*9.8*0.5*(1 - cos(0.3)) + 0.5*(0.02 + (1.5 + 0.4)*0.25)*0.4^2
        d = ($3 - e)/e; if (d < 0) d = -d
        printf "energy at t = 0: %.12g, closed form %.12g, relative difference %.2e (limit 1e-6: the table has 7 digits)\n", $3, e, d
        ok = d < 1e-6; seen = 1; e0 = $3 }
     !/^ *[-a-zA-Z(%]/ && NF == 3 && $1 == 1 { e1 = $3 }
     END { printf "energy at t = 1 s: %.12g (less: the damper)\n", e1; exit !(seen && ok && e1 < e0) }' ns.1 || { echo "FAIL: energy"; head ns.1; exit 1; }
