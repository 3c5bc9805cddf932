#!/bin/sh
# tests/e2e/setdt.sh - prescribed motion (language.md 6.1): SetDt and SetNoDt.
#  1. inputs/robot_arm_circle.mg, a two-link arm whose end point SetDt drives round a circle (the
#     joint angles from inverse kinematics): the end point, from the arm's kinematics, on its
#     circle at its place to 1e-9 m and at its velocity to 1e-9 m/s along the run; the joint torques
#     from the rows that the prescribed speeds keep (GetGeneralizedEffectiveForce - GetGeneralizedForce;
#     Kane's rows vanish with them) equal to the inverse
#     dynamics written by hand (M(q) q'' + C(q, q') + G(q), the textbook form for two uniform rods)
#     to 1e-9 relative, with the same q, q', q''; and, independently of mgc's derivatives, equal to
#     the hand formula with q' and q'' found in awk from the circle's velocity and acceleration
#     through the arm's Jacobian (to the 7 printed digits).
#  2. tests/scripts/setdt_pendulum.mg: an auxiliary speed (SetDt( ur = 0 )): its row gives the rod's
#     tension, equal to m*(g*cos(q) + L*q'^2) to 1e-9 relative along an integrated swing; mgc --check
#     derives the swing again with the prescribed speed applied and agrees to 1e-9.
#  3. tests/scripts/setdt_responses.mg: the responses of SetDt (x and each derivative) and SetNoDt
#     (x alone).
set -u
. "$(dirname "$0")/lib/common.sh"
export LC_ALL=C

# ---- 1. the robot arm -----------------------------------------------------------------------------
sed '/^Input  tFinal/i\
IA = mA*LA^2/12\
IB = mB*LB^2/12\
M11 = IA + IB + mA*(LA/2)^2 + mB*(LA^2 + (LB/2)^2 + 2*LA*(LB/2)*cos(qB))\
M12 = IB + mB*((LB/2)^2 + LA*(LB/2)*cos(qB))\
M22 = IB + mB*(LB/2)^2\
hh = mB*LA*(LB/2)*sin(qB)\
HA = M11*qA'"''"' + M12*qB'"''"' - hh*(2*qA'"'"'*qB'"'"' + qB'"'"'^2) + (mA*LA/2 + mB*LA)*g*cos(qA) + mB*(LB/2)*g*cos(qA+qB)\
HB = M12*qA'"''"' + M22*qB'"''"' + hh*qA'"'"'^2 + mB*(LB/2)*g*cos(qA+qB)\
DA = TA - HA\
DB = TB - HB\
Kane = System.GetDynamicsKane()\
K1 = Kane[1]\
K2 = Kane[2]\
Output t s, DA N*m, DB N*m, HA N*m, HB N*m, K1 N*m, K2 N*m' "$top/inputs/robot_arm_circle.mg" > robot_arm_circle.mg
check "the hand-written inverse dynamics were added" grep -q "^HA = M11\*qA'' + M12\*qB''" robot_arm_circle.mg
"$mgc" --echo robot_arm_circle.mg > echo.txt 2> err.txt
check "robot_arm_circle.mg compiles" test $? -eq 0
check "robot_arm_circle.mg: no diagnostics" test ! -s err.txt
[ -s err.txt ] && cat err.txt
for want in "qB = acos(" "qB' = " "qB'' = " "qA = atan2(" "qA' = " "qA'' = " "TA = " "TB = "; do
    grep -q -- "^-> ([0-9]*) $want" echo.txt || { echo "FAIL no response $want"; fail=1; }
done
./robot_arm_circle > /dev/null 2>&1
check "robot_arm_circle runs" test $? -eq 0
awk 'NF == 10 && $1 + 0 == $1 { n++
         for (i = 6; i <= 8; i++) { d = $i < 0 ? -$i : $i; if (d > p) p = d }
         for (i = 9; i <= 10; i++) { d = $i < 0 ? -$i : $i; if (d > v) v = d } }
     END { printf "  %d rows: the end point off its circle or its place by at most %.1e m, off its velocity by %.1e m/s\n", n, p, v
           exit !(n >= 63 && p < 1e-9 && v < 1e-9) }' robot_arm_circle.2
check "the end point on its circle to 1e-9 m and 1e-9 m/s" test $? -eq 0
awk 'NF == 7 && $1 + 0 == $1 { n++
         for (i = 2; i <= 3; i++) { d = $i < 0 ? -$i : $i; if (d > e) e = d }
         for (i = 4; i <= 5; i++) { d = $i < 0 ? -$i : $i; if (d > s) s = d }
         for (i = 6; i <= 7; i++) { d = $i < 0 ? -$i : $i; if (d > k) k = d } }
     END { printf "  %d rows: the torques minus the hand-written ones at most %.1e N*m (torques up to %.3g N*m); Kane'"'"'s rows with them at most %.1e N*m\n", n, e, s, k
           exit !(n >= 63 && s > 1 && e < 1e-9*s && k < 1e-9*s) }' robot_arm_circle.1
check "the torques equal the hand-written inverse dynamics to 1e-9 relative" test $? -eq 0
# the same torques from t alone: inverse kinematics, q' = J^-1 v, q'' = J^-1 (a - Jdot q')
awk 'function acos(c) { return atan2(sqrt(1 - c*c), c) }
     BEGIN { LA = 0.5; LB = 0.4; g = 9.81; xc = 0.5; yc = 0.2; R = 0.15; w = 2; mA = 3; mB = 2; d2r = atan2(0, -1)/180 }
     NF == 10 && $1 + 0 == $1 { n++; t = $1
         X = xc + R*cos(w*t); Y = yc + R*sin(w*t)
         q2 = acos((X*X + Y*Y - LA*LA - LB*LB)/(2*LA*LB))
         q1 = atan2(Y, X) - atan2(LB*sin(q2), LA + LB*cos(q2))
         s1 = sin(q1); c1 = cos(q1); s12 = sin(q1 + q2); c12 = cos(q1 + q2)
         j11 = -LA*s1 - LB*s12; j12 = -LB*s12; j21 = LA*c1 + LB*c12; j22 = LB*c12; det = j11*j22 - j12*j21
         vx = -R*w*sin(w*t); vy = R*w*cos(w*t)
         u1 = (j22*vx - j12*vy)/det; u2 = (-j21*vx + j11*vy)/det
         ax = -R*w*w*cos(w*t) - (-LA*c1*u1*u1 - LB*c12*(u1 + u2)^2)
         ay = -R*w*w*sin(w*t) - (-LA*s1*u1*u1 - LB*s12*(u1 + u2)^2)
         a1 = (j22*ax - j12*ay)/det; a2 = (-j21*ax + j11*ay)/det
         IA = mA*LA*LA/12; IB = mB*LB*LB/12
         M11 = IA + IB + mA*LA*LA/4 + mB*(LA*LA + LB*LB/4 + LA*LB*cos(q2))
         M12 = IB + mB*(LB*LB/4 + LA*LB/2*cos(q2)); M22 = IB + mB*LB*LB/4; h = mB*LA*LB/2*sin(q2)
         T1 = M11*a1 + M12*a2 - h*(2*u1*u2 + u2*u2) + (mA*LA/2 + mB*LA)*g*c1 + mB*LB/2*g*c12
         T2 = M12*a1 + M22*a2 + h*u1*u1 + mB*LB/2*g*c12
         d = $2 - q1/d2r; if (d < 0) d = -d; if (d > dq) dq = d
         d = $3 - q2/d2r; if (d < 0) d = -d; if (d > dq) dq = d
         d = ($4 - T1)/(T1 < 0 ? -T1 : T1); if (d < 0) d = -d; if (d > dt) dt = d
         d = ($5 - T2)/(T2 < 0 ? -T2 : T2); if (d < 0) d = -d; if (d > dt) dt = d }
     END { printf "  %d rows: the joint angles within %.1e deg, the torques within %.1e relative of the closed forms from t\n", n, dq, dt
           exit !(n >= 63 && dq < 1e-4 && dt < 1e-5) }' robot_arm_circle.2
check "the angles and torques equal those found from t alone (7 printed digits)" test $? -eq 0

# ---- 2. an auxiliary speed: the tension of a pendulum's rod --------------------------------------
"$mgc" "$top/tests/scripts/setdt_pendulum.mg" > /dev/null 2> err.txt
check "setdt_pendulum.mg compiles" test $? -eq 0
check "setdt_pendulum.mg: no diagnostics" test ! -s err.txt
./setdt_pendulum > /dev/null 2>&1
check "setdt_pendulum runs" test $? -eq 0
awk 'NF == 5 && $1 + 0 == $1 { n++; d = $5 < 0 ? -$5 : $5; if (d > e) e = d; s = $4 < 0 ? -$4 : $4; if (s > m) m = s
                               if (n == 1) { q0 = $2; u0 = $3 } }
     END { printf "  %d rows: Tn - m*(g*cos(q) + L*q'"'"'^2) at most %.1e N (Tn up to %.4g N)\n", n, e, m
           exit !(n == 41 && q0 == 60 && u0 == 1 && m > 10 && e < 1e-9*m) }' setdt_pendulum.1
check "the row of the prescribed auxiliary speed gives the rod's tension to 1e-9 relative" test $? -eq 0

# mgc --check derives the swing again (Gibbs-Appell, Lagrange) with ur = 0 applied
v=$("$mgc" --check "$top/tests/scripts/setdt_pendulum.mg" 2>/dev/null | tail -1)
echo "  --check: $v"
awk -v v="${v#max relative difference: }" 'BEGIN { exit !(v + 0 < 1e-9) }'
check "mgc --check agrees with the prescribed auxiliary speed to 1e-9" test $? -eq 0

# ---- 3. the responses ------------------------------------------------------------------------------
cp "$top/tests/scripts/setdt_responses.mg" resp.mg
"$mgc" --echo resp.mg > out.txt 2> err.txt
check "resp.mg compiles" test $? -eq 0
check "resp.mg: SetDt redefines y with the warning of 0.7" \
    grep -qxF "resp.mg:9:19: warning: 'y' is redefined; use ':=' to redefine on purpose" err.txt
check "resp.mg: one diagnostic" test "$(grep -c ': warning: ' err.txt)" -eq 1 -a "$(grep -c ': error: ' err.txt)" -eq 0
while IFS= read -r want; do
    grep -qxF -- "$want" out.txt || { echo "FAIL no line: $want"; fail=1; }
done <<'TXT'
-> (7) x = R*cos(t*w)
-> (8) x' = -R*w*sin(t*w)
-> (9) x'' = -R*w^2*cos(t*w)
-> (11) y = t^2*R
-> (13) v = x' + y'
-> (15) z = t^3*R
-> (16) z' = 3*t^2*R
-> (17) z'' = 6*t*R
-> (18) y = t
-> (19) y' = 1
-> (20) y'' = 0
TXT
exit $fail
