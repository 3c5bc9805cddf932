#!/bin/sh
# tests/e2e/inertia_args.sh - language.md 2: a mass or inertia argument `name = expr` declares an
# expression constant (1.3), and later arguments may use it: C.SetInertia( Ccm, B, J =
# 0.25*mWheel*R^2, I = 2*J, J ) and D.SetMassInertia( mD = 1 kg, K = mD*R^2/4, K, 2*K ).
# C spins about Cx> = Bx> while B turns about Nz> at the same rate q', D about Dy>; so the kinetic
# energy is (J + K/2)*q'^2 = (0.25*mWheel*R^2 + mD*R^2/8)*q'^2 = 0.225 J for mWheel = 2 kg,
# R = 0.3 m, mD = 1 kg, q' = 2 rad/s, constant in time (no forces).
set -u
cat > si.mg <<'MG'
NewtonianFrame N
RigidFrame B
RigidBody C, D
Constant mWheel = 2 kg, R = 0.3 m
Variable q''
C.SetMass( mWheel )
C.SetInertia( Ccm, B, J = 0.25*mWheel*R^2, I = 2*J, J )
D.SetMassInertia( mD = 1 kg, K = mD*R^2/4, K, 2*K )
B.RotateZ( N, q )
C.RotateX( B, q )
D.RotateY( N, q )
Ccm.Translate( No, 0> )
Dcm.Translate( No, 0> )
KE = System.GetKineticEnergy()
Zero = System.GetDynamicsKane()
Input q = 0.1 rad, q' = 2 rad/s, tFinal = 1 s, tStep = 0.5 s
Output t s, KE J, I kg*m^2
ODE( Zero, q'' ) si
MG
"$MGC" --echo si.mg > echo.txt 2> err.txt || { echo "FAIL: mgc"; cat err.txt; exit 1; }
[ -s err.txt ] && { echo "FAIL: diagnostics"; cat err.txt; exit 1; }
for want in "-> (32) KE = J*q'^2 + K*q'^2/2" "-> (34) Zero[1] = 2*J*q'' + K*q''"; do
    grep -qxF -- "$want" echo.txt || { echo "FAIL: no line '$want'"; grep -- '->' echo.txt; exit 1; }
done
./si > /dev/null || { echo "FAIL: ./si"; exit 1; }
awk '!/^ *[-a-zA-Z(%]/ && NF == 3 {
        d = ($2 - 0.225)/0.225; if (d < 0) d = -d; if (d > worst) worst = d
        di = ($3 - 0.09)/0.09; if (di < 0) di = -di; if (di > worsti) worsti = di; n++ }
     END { printf "%d rows: KE = 0.225 J within %.1e, I = 2*J = 0.09 kg*m^2 within %.1e (limit 1e-6)\n", n, worst, worsti
           exit !(n == 3 && worst < 1e-6 && worsti < 1e-6) }' si.1
