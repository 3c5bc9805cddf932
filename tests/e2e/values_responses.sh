#!/bin/sh
# Issue 14, points 4, 5 and 9: matrices as values (language.md 0.7, 0.8, 0.9), the responses
# of a name (0.7, 11.2: Echo(KE) and a lone KE print its definition one level deep), and the
# magnitude of a zero vector (sqrt(0) is 0, and 0 fits every dimension, 9.6).  The responses
# are compared as text with what language.md 11.1 prints.
set -u
fail=0
cat > v.mg <<'MG'
NewtonianFrame N
RigidFrame B
Variable q'', x''
Constant mA = 2 kg, m2 = 3 kg
B.RotateZ(N, q)
Mx = [1, 2; 3, 4]
Mx[2,1]
Rm = B.GetRotationMatrix(N)
Rm[2,1]
c = Rm[1,1]*Mx[1,2]
KE = mA*x'^2/2 + m2*q'^2/2
Echo(KE)
KE
Echo(2*KE)
Kb = 3*KE
Kb
Sp = GetMagnitude(x'*Nx> - x'*Nx>)
r0 = sqrt(0)
MG
"$MGC" --echo v.mg > out.txt 2> err.txt || { echo "FAIL: mgc exit status"; cat err.txt; exit 1; }
[ -s err.txt ] && { echo "FAIL: diagnostics"; cat err.txt; fail=1; }
while IFS='|' read -r want; do
    grep -qxF -- "$want" out.txt || { echo "FAIL: no line: $want"; fail=1; }
done <<'TXT'
-> (10) Mx = [1, 2;  3, 4]
-> (12) Mx[2,1] = 3
-> (14) Rm = [cos(q), sin(q), 0;  -sin(q), cos(q), 0;  0, 0, 1]
-> (16) Rm[2,1] = -sin(q)
-> (18) c = 2*cos(q)
-> (20) KE = mA*x'^2/2 + m2*q'^2/2
-> (22) KE = mA*x'^2/2 + m2*q'^2/2
-> (24) KE = mA*x'^2/2 + m2*q'^2/2
-> (26) 2*KE = mA*x'^2 + m2*q'^2
-> (28) Kb = 3*KE
-> (30) Kb = 3*KE
-> (32) Sp = 0
-> (34) r0 = 0
TXT
# errors for matrices: past the end, a matrix where a scalar is expected
cat > bad.mg <<'MG'
Mx = [1, 2; 3, 4]
a = Mx[3,1]
b = Mx + 1
MG
"$MGC" bad.mg > /dev/null 2> err.txt && { echo "FAIL: bad.mg accepted"; fail=1; }
grep -q "^bad.mg:2:5: error: index \[3,1\] is past the end of a 2x2 matrix$" err.txt || { echo "FAIL: past the end"; cat err.txt; fail=1; }
# a moment of inertia written with its unit (issue 14, point 8): SI value, no diagnostics
cat > mi.mg <<'MG'
NewtonianFrame N
RigidBody B
Variable q''
B.SetMassInertia( mB = 2 kg, 1 kg*m^2, 2 kg*m^2, 30000 g*cm^2 )
B.RotateZ( N, q )
Bcm.Translate( No, 0> )
H = Dot( B.GetAngularMomentum(Bcm), Bz> )
MG
"$MGC" --echo mi.mg > out.txt 2> err.txt || { echo "FAIL: mi.mg"; cat err.txt; fail=1; }
[ -s err.txt ] && { echo "FAIL: mi.mg diagnostics"; cat err.txt; fail=1; }
grep -qxF -- "-> (14) H = 0.003*q'" out.txt || { echo "FAIL: 30000 g*cm^2 is not 0.003 kg*m^2"; grep -- '->' out.txt; fail=1; }
# the zero magnitude in a table with a unit: every row 0
cat > z.mg <<'MG'
NewtonianFrame N
Variable x''
Constant k = 1 N/m, m = 1 kg
x'' = -k*x/m
Sp = GetMagnitude(x'*Nx> - x'*Nx>)
Input x = 1 m, x' = 0 m/s, tFinal = 1 s, tStep = 0.5 s
Output t s, x m, Sp m/s
ODE() z
MG
"$MGC" z.mg 2> err.txt || { echo "FAIL: z.mg"; cat err.txt; exit 1; }
./z -q > /dev/null 2>&1 || ./z > /dev/null 2>&1 || { echo "FAIL: ./z"; fail=1; }
awk '$1 ~ /^[0-9.]/ { n++; if ($3 + 0 != 0) bad = 1 } END { exit !(n == 3 && !bad) }' z.1 || { echo "FAIL: Sp column"; cat z.1; fail=1; }
exit $fail
