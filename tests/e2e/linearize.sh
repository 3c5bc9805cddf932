#!/bin/sh
# tests/e2e/linearize.sh - Linearize, Linearize0, Linearize1 and GetTaylorSeries (language.md 7.9)
# against closed forms: sin(q) about 0 is q and about pi is pi - q; the series of cos(q) to
# order 4 is 1 - q^2/2 + q^4/24 (order 5 is 0, order 6 -q^6/720); 1/(1-q) to order 5; the terms
# of q^2*p about (1, 2) by degree, their sum to degree 3 is q^2*p; Linearize is Linearize0 plus
# Linearize1; arrays, vectors and matrices element by element; a dependent speed (p' = 2*q')
# counts through its definition; Kane's equations of a double pendulum (point masses, absolute
# angles) about the lower equilibrium give the textbook M = [(m1+m2)*L1^2, m2*L1*L2; m2*L1*L2,
# m2*L2^2] and K = [(m1+m2)*g*L1, 0; 0, m2*g*L2] with no damping term, Lagrange's equations the
# same, the quadratic terms 0 and the cubic ones their closed form. Each ShouldBeZero is an exact
# symbolic difference that must print 0. Last, the example of docs/manual.md: the natural
# frequencies of a numeric double pendulum by GetEigen against the closed form, to 1e-12.
set -u
. "$(dirname "$0")/lib/common.sh"
cat > series.mg <<'MG'
% Linearize and GetTaylorSeries (language.md 7.9), checked against closed forms
NewtonianFrame N
RigidFrame     A, B
Particle       Q1, Q2
Constant       L1, L2, g, kc, a
Variable       q'', p'', q1'', q2''
%
% ---- a pendulum: sin(q) about 0 and about pi, cos(q) to order 4 ----
S0 = Linearize( sin(q), q = 0 )
Spi = Linearize( sin(q), q = pi )
C4 = GetTaylorSeries( cos(q), 0:4, q = 0 )
ShouldBeZero1 = Expand( Explicit( C4 - (1 - q^2/2 + q^4/24) ) )
C2 = GetTaylorSeries( cos(q), 2:2, q )
C5 = GetTaylorSeries( cos(q), 5:5, q )
C6 = GetTaylorSeries( cos(q), 6:6, q )
Geo = GetTaylorSeries( 1/(1 - q), 0:5, q )
ShouldBeZero2 = Expand( Explicit( Geo - (1 + q + q^2 + q^3 + q^4 + q^5) ) )
% two variables about (1, 2): F(1,2) + grad.(dx) + the quadratic and cubic terms of q^2*p
T13 = GetTaylorSeries( q^2*p, 0:3, q = 1, p = 2 )
ShouldBeZero3 = Expand( Explicit( T13 - q^2*p ) )
T2 = GetTaylorSeries( q^2*p, 2:2, q = 1, p = 2 )
ShouldBeZero4 = Expand( Explicit( T2 - (2*(q-1)^2 + 2*(q-1)*(p-2)) ) )
Lexp0 = Linearize0( kc*exp(q), q = 1 )
Lexp1 = Linearize1( kc*exp(q), q = 1 )
Lexp = Linearize( kc*exp(q), q = 1 )
ShouldBeZero5 = Expand( Explicit( Lexp - Lexp0 - Lexp1 ) )
% with a unit: 90 deg is the double nearest pi/2, whose cosine is 6.1e-17
Ldeg = Linearize( sin(q), q = 90 deg )
%
% ---- arrays, vectors, matrices: element by element; names through their definitions ----
Arr[1] = sin(q)
Arr[2] = cos(q + p)
LArr = Linearize( Arr, q, p = a )
v> = sin(q)*Ax> + p*cos(q)*Ay>
Lv> = Linearize( v>, q, p = 1 )
Mat = [sin(q), q^2; cos(p), kc*tan(p)]
LMat = Linearize( Mat, q, p )
E = kc*sin(q)^2
LE = GetTaylorSeries( E, 0:2, q )
%
% ---- a dependent speed counts through its definition ----
Fp = p'^2 + q
p' = 2*q'
LFp = Linearize( Fp, q = 0, q' = 1 )
%
MG
cat > pendulum.mg <<'MG'
NewtonianFrame N
RigidFrame     A, B
Particle       Q1, Q2
Constant       L1, L2, g
Variable       q1'', q2''
% ---- Kane's equations of a double pendulum (point masses m1, m2 on massless rods L1, L2,
% absolute angles from the downward vertical) about the lower equilibrium: the textbook
% M = [(m1+m2)*L1^2, m2*L1*L2; m2*L1*L2, m2*L2^2], K = [(m1+m2)*g*L1, 0; 0, m2*g*L2], C = 0 ----
Q1.SetMass( m1 )
Q2.SetMass( m2 )
A.RotateZ( N, q1 )
B.RotateZ( N, q2 )
Q1.Translate( No, L1*Ax> )
Q2.Translate( Q1, L2*Bx> )
System.AddForceGravity( g*Nx> )
Kane = System.GetDynamicsKane()
Lin = Linearize( Kane, q1 = 0, q2 = 0, q1' = 0, q2' = 0, q1'' = 0, q2'' = 0 )
M = D( Lin, [q1'', q2''] )
K = D( Lin, [q1, q2] )
C = D( Lin, [q1', q2'] )
Lin0 = Linearize0( Kane, q1 = 0, q2 = 0, q1' = 0, q2' = 0, q1'' = 0, q2'' = 0 )
ShouldBeZeroM = Expand( [M[1,1] - (m1+m2)*L1^2; M[1,2] - m2*L1*L2; M[2,1] - m2*L1*L2; M[2,2] - m2*L2^2] )
ShouldBeZeroK = Expand( [K[1,1] - (m1+m2)*g*L1; K[1,2]; K[2,1]; K[2,2] - m2*g*L2] )
% Lagrange's equations linearized agree with Kane's
Lagrange = System.GetDynamicsLagrange()
LinL = Linearize( Lagrange, q1 = 0, q2 = 0, q1' = 0, q2' = 0, q1'' = 0, q2'' = 0 )
ShouldBeZeroL = Expand( Explicit( LinL - Lin ) )
% the quadratic terms: the centripetal terms vanish about rest, the gravity ones are cubic
Quad = GetTaylorSeries( Kane, 2:2, q1 = 0, q2 = 0, q1' = 0, q2' = 0, q1'' = 0, q2'' = 0 )
% the cubic terms of the first equation: -L1*L2*m2*q2''*(q1-q2)^2/2 from cos(q1-q2), the
% centripetal -L1*L2*m2*q2'^2*(q2-q1) and gravity's -(m1+m2)*g*L1*q1^3/6
Cubic = GetTaylorSeries( Kane, 3:3, q1 = 0, q2 = 0, q1' = 0, q2' = 0, q1'' = 0, q2'' = 0 )
ShouldBeZeroC = Expand( Explicit( Cubic[1] + L1*L2*m2*q2''*(q1-q2)^2/2 + L1*L2*m2*q2'^2*(q2-q1) + (m1+m2)*g*L1*q1^3/6 ) )
MG
for s in series pendulum; do
    "$mgc" --echo --no-build $s.mg > $s.txt 2> $s.err || { echo "FAIL: mgc $s.mg"; cat $s.err; exit 1; }
    [ -s $s.err ] && { echo "FAIL: diagnostics from $s.mg"; cat $s.err; exit 1; }
done
cat > want.txt <<'TXT'
-> (10) S0 = q
-> (12) Spi = pi - q
-> (14) C4 = -q^2/2 + q^4/24 + 1
-> (16) ShouldBeZero1 = 0
-> (18) C2 = -q^2/2
-> (20) C5 = 0
-> (22) C6 = -q^6/720
-> (26) ShouldBeZero2 = 0
-> (31) ShouldBeZero3 = 0
-> (33) T2 = 2*(q-1)*(p-2) + 2*(q-1)^2
-> (35) ShouldBeZero4 = 0
-> (37) Lexp0 = kc*exp(1)
-> (39) Lexp1 = kc*(q-1)*exp(1)
-> (43) ShouldBeZero5 = 0
-> (46) Ldeg = 6.123234E-17*q + 1
-> (54) LArr = [q;  cos(a) + (a-q-p)*sin(a)]
-> (58) Lv> = q*Ax> + p*Ay>
-> (62) LMat = [q, 0;  1, kc*p]
-> (66) LE = kc*q^2
-> (74) LFp = q + 8*q' - 4
-> (36) M = [L1^2*(m1+m2), L1*L2*m2;  L1*L2*m2, L2^2*m2]
-> (38) K = [L1*g*m1 + L1*g*m2, 0;  0, L2*g*m2]
-> (40) C = [0, 0;  0, 0]
-> (42) Lin0 = [0;  0]
-> (44) ShouldBeZeroM = [0;  0;  0;  0]
-> (46) ShouldBeZeroK = [0;  0;  0;  0]
-> (54) ShouldBeZeroL = [0;  0]
-> (57) Quad = [0;  0]
-> (63) ShouldBeZeroC = 0
TXT
cat series.txt pendulum.txt > all.txt
n=0
while IFS= read -r want; do
    n=$((n+1))
    grep -qxF -- "$want" all.txt || { echo "FAIL: no line '$want'"; fail=1; }
done < want.txt
[ $fail -eq 0 ] || { grep -- '->' all.txt; exit 1; }
echo "ok   $n responses of Linearize and GetTaylorSeries equal their closed forms"

# the example of docs/manual.md, "Linear analysis": the natural frequencies squared of the double
# pendulum (m1 = 2 kg, m2 = 1 kg, L1 = 1 m, L2 = 0.5 m) from GetEigen( GetInverse(M)*K ), against
# the roots of det(K - w*M) = 0 with the textbook M and K, to 1e-12 relative
cat > modes.mg <<'MG'
NewtonianFrame N
RigidFrame     A, B
Particle       Q1, Q2
Constant       L1 = 1 m, L2 = 0.5 m, g = 9.81 m/s^2
Q1.SetMass( m1 = 2 kg )
Q2.SetMass( m2 = 1 kg )
Variable       q1'', q2''
A.RotateZ( N, q1 )
B.RotateZ( N, q2 )
Q1.Translate( No, L1*Ax> )
Q2.Translate( Q1, L2*Bx> )
System.AddForceGravity( g*Nx> )
Kane = System.GetDynamicsKane()
Lin = Linearize( Kane, q1 = 0, q2 = 0, q1' = 0, q2' = 0, q1'' = 0, q2'' = 0 )
M = D( Lin, [q1'', q2''] )
K = D( Lin, [q1, q2] )
SetDigits( 15 )
OmegaSquared = GetEigen( GetInverse(M)*K )
Quit
MG
"$mgc" --echo modes.mg > modes.txt 2> modes.err || { echo "FAIL: mgc modes.mg"; cat modes.err; exit 1; }
awk '/^-> \([0-9]+\) OmegaSquared = \[/ {
    s = $0; sub(/^[^[]*\[/, "", s); sub(/\].*/, "", s); n = split(s, w, ";")
    m1 = 2; m2 = 1; L1 = 1; L2 = 0.5; g = 9.81
    M11 = (m1 + m2)*L1^2; M12 = m2*L1*L2; M22 = m2*L2^2; K11 = (m1 + m2)*g*L1; K22 = m2*g*L2
    a = M11*M22 - M12^2; b = -(K11*M22 + K22*M11); c = K11*K22
    r1 = (-b - sqrt(b*b - 4*a*c))/(2*a); r2 = (-b + sqrt(b*b - 4*a*c))/(2*a)
    e1 = (w[1] - r1)/r1; e2 = (w[2] - r2)/r2; if (e1 < 0) e1 = -e1; if (e2 < 0) e2 = -e2
    found = 1
    printf "%s omega^2 = %.15g, %.15g 1/s^2; closed form %.15g, %.15g (relative %.1e, %.1e; limit 1e-12)\n",
        (n == 2 && e1 <= 1e-12 && e2 <= 1e-12) ? "ok  " : "FAIL", w[1] + 0, w[2] + 0, r1, r2, e1, e2
    exit !(n == 2 && e1 <= 1e-12 && e2 <= 1e-12) }
END { if (!found) { print "FAIL: no OmegaSquared response"; exit 1 } }' modes.txt || fail=1
exit $fail
