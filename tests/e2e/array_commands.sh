#!/bin/sh
# tests/e2e/array_commands.sh - commands on arrays, vectors and matrices (language.md 0.8, 7.5,
# 7.8, 7.9, 11.2): the Jacobian D([Fx; Fy; Fz], [qA, qB, qC]), D(array, x) element by element, Echo
# of a matrix, a vector and a rotation matrix, FactorQuadratic/Expand/Explicit/Evaluate on a whole
# array (the statement FactorQuadratic(Dyn, ...) replaces each element of Dyn), Express of an
# array of vectors, partial velocities for the generalized speeds (default and listed). Exact responses.
set -u
cat > arr.mg <<'MG'
NewtonianFrame N
RigidFrame C
Variable qA'', qB'', qC''
Constant k, m
C.RotateZ( N, qA )
Fx = k*qA*qB
Fy = qB^2*qC
Fz = sin(qC)*qA
J = D([Fx; Fy; Fz], [qA, qB, qC])
Echo( J )
Echo( w_C_N>, C_N )
Dyn[1] = (qA + qB)*(qA - qB)
Dyn[2] = (qA + qC)^2
FactorQuadratic( Dyn, qA, qB )
E = Expand( Dyn )
X = Explicit( Dyn )
v[1] = k*Cx>
v[2] = m*Cy>
W = Express( v, N )
Q = D( Dyn, qA )
Z = Evaluate( Dyn, qA = 1, qB = 2 )
MG
"$MGC" --echo --no-build arr.mg > echo.txt 2> err.txt || { echo "FAIL: mgc"; cat err.txt; exit 1; }
[ -s err.txt ] && { echo "FAIL: diagnostics"; cat err.txt; exit 1; }
cat > want.txt <<'TXT'
-> (16) J = [qB*k, qA*k, 0;  0, 2*qB*qC, qB^2;  sin(qC), 0, qA*cos(qC)]
-> (18) J = [qB*k, qA*k, 0;  0, 2*qB*qC, qB^2;  sin(qC), 0, qA*cos(qC)]
-> (20) w_C_N> = qA'*Cz>
-> (21) C_N = [cos(qA), sin(qA), 0;  -sin(qA), cos(qA), 0;  0, 0, 1]
-> (27) Dyn[1] = -qB^2 + qA^2
-> (28) Dyn[2] = qA^2 + 2*qA*qC + qC^2
-> (30) E = [-qB^2 + qA^2;  qA^2 + 2*qA*qC + qC^2]
-> (32) X = [-qB^2 + qA^2;  qA^2 + 2*qA*qC + qC^2]
-> (38) W = [k*cos(qA)*Nx> + k*sin(qA)*Ny>;  -m*sin(qA)*Nx> + m*cos(qA)*Ny>]
-> (40) Q = [2*qA;  2*qA + 2*qC]
-> (42) Z = [-3;  2*qC + qC^2 + 1]
TXT
fail=0
while IFS= read -r want; do
    grep -qxF -- "$want" echo.txt || { echo "FAIL: no line '$want'"; fail=1; }
done < want.txt
[ $fail -eq 0 ] || { grep -- '->' echo.txt; exit 1; }
# Dt and D element by element, of arrays of vectors (with the frame) and of matrices
cat > edge.mg <<'MG'
NewtonianFrame N
RigidFrame B
Variable q''
B.RotateZ(N, q)
v[1] = q*Bx>
v[2] = q^2*By>
b = Dt(v, N)
c = D(v, q)
M = [q, q^2; 1, q]
d = Dt(M)
f = D(M, q)
h = Dt([q; q^2])
MG
"$MGC" --echo --no-build edge.mg > edge.txt 2> edge.err || { echo "FAIL: mgc edge.mg"; cat edge.err; exit 1; }
cat > want2.txt <<'TXT'
-> (13) b = [q'*Bx> + q*q'*By>;  -q^2*q'*Bx> + 2*q*q'*By>]
-> (15) c = [Bx>;  2*q*By>]
-> (19) d = [q', 2*q*q';  0, q']
-> (21) f = [1, 2*q;  0, 1]
-> (23) h = [q';  2*q*q']
TXT
while IFS= read -r want; do
    grep -qxF -- "$want" edge.txt || { echo "FAIL: no line '$want'"; fail=1; }
done < want2.txt
[ $fail -eq 0 ] || { grep -- '->' edge.txt; exit 1; }
# GetPartialVelocity(N) and GetPartialAngularVelocity(N) without a speed: one partial per
# independent generalized speed (7.8), the defaults of 1.6 (x', y', q'; z of order 1 is none)
# when no SetGeneralizedSpeed came, then the list it gives, less a speed SolveDt made dependent
cat > part.mg <<'MG'
NewtonianFrame N
RigidFrame B
Particle Q
Variable x'', y'', q'', z'
B.RotateZ(N, q)
Q.Translate(No, x*Nx> + y*Bx> + z*Ny>)
pv = Q.GetPartialVelocity(N)
pw = B.GetPartialAngularVelocity(N)
SetGeneralizedSpeed(q', x', y')
pu = Q.GetPartialVelocity(N)
Roll = y' - x'
SolveDt(Roll, y')
pd = Q.GetPartialVelocity(N)
MG
"$MGC" --echo --no-build part.mg > part.txt 2> part.err || { echo "FAIL: mgc part.mg"; cat part.err; exit 1; }
cat > want3.txt <<'TXT'
-> (14) pv = [Nx>;  Bx>;  y*By>]
-> (16) pw = [0>;  0>;  Bz>]
-> (19) pu = [y*By>;  Nx>;  Bx>]
-> (26) pd = [y*By>;  Nx> + Bx>]
TXT
while IFS= read -r want; do
    grep -qxF -- "$want" part.txt || { echo "FAIL: no line '$want'"; fail=1; }
done < want3.txt
[ $fail -eq 0 ] || { grep -- '->' part.txt; exit 1; }
echo "array commands: $(cat want.txt want2.txt want3.txt | wc -l) responses as expected"
