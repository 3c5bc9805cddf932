#!/bin/sh
# tests/e2e/welded.sh - the welded rule of language.md 4.1/4.2 (issue 23): Translate and
# SetPositionVelocity use B's two-point formulas when P and O are both welded to one frame B by
# their declarations (Point P(B), Bcm), or when B is named (the three-argument forms); otherwise
# they differentiate the position, and nothing is inferred.  A ball B spins by q about Bx> = Cx>
# on a carrier C turned by th about Nz>; Ba (Point Ba(B)) is the ball's material point at -R*Cy>
# from Bcm, so v_Ba_N> = v_Bcm_N> + Cross(w_B_N>, -R*Cy>) holds the spin term -R*q'*Cz>
# (= -R*sin(q)*q'*By> - R*cos(q)*q'*Bz>), which the differentiating rule (Dt(-R*Cy>, N) = R*th'*Cx>,
# C's point there) lacks; a point of RigidFrame D(B) is welded to B too.  The responses below fail
# under the old rule (checked by hand: mgc before the welded rule printed v_Ba_N> = x'*Nx> +
# R*th'*Cx> and v_Q_N> = 0>).
set -u
. "$(dirname "$0")/lib/common.sh"
cat > w.mg <<'EOF'
NewtonianFrame N
RigidBody B
RigidFrame C
Particle Q
Point Ba( B ), Pw( B ), E, P
Constant R = 0.1 m
Variable x'', th'', q'', s''
C.RotateZ( N, th )
B.RotateX( C, q )
Bcm.Translate( No, x*Nx> )
Q.SetPositionVelocity( No, x*Nx> )
E.SetPositionVelocity( Bcm, s*Bx> )
Ba.Translate( Bcm, -R*Cy> )
Ba.SetPositionVelocity( Bcm, -R*Cy> )
P.Translate( Bcm, -R*Cy>, B )
P.SetPositionVelocity( Bcm, -R*Cy>, B )
Pw.Translate( Bcm, s*Bx> )
RigidFrame D( B )
Point Dp( D )
Dp.SetPositionVelocity( Bcm, -R*Cy> )
EOF
"$mgc" --echo w.mg > w.txt 2> w.err || { echo "FAIL: mgc w.mg"; cat w.err; exit 1; }
has() { grep -qxF -- "$1" w.txt || { echo "FAIL: no line '$1' in:"; grep -- '->' w.txt; fail=1; }; }
ball_v="x'*Nx> - R*sin(q)*q'*By> - R*cos(q)*q'*Bz> + R*th'*Cx>"
ball_a="x''*Nx> + (-R*sin(q)*q''+R*cos(q)*q'^2)*By> + (-R*cos(q)*q''-R*sin(q)*q'^2)*Bz> + R*th''*Cx> + R*th'^2*Cy>"
# a particle is welded to nothing: SetPositionVelocity differentiates (never 0>)
has "-> (24) v_Q_N> = x'*Nx>"
# a point declared without a frame, from Bcm: nothing is inferred (no B from Bcm), so s' is kept
has "-> (27) v_E_N> = x'*Nx> + s'*Bx> + s*th'*Cy>"
# Ba and Bcm welded to B: the two-point formulas, for Translate (velocity and acceleration) and SetPositionVelocity
has "-> (30) v_Ba_N> = $ball_v"
has "-> (31) a_Ba_N> = $ball_a"
has "-> (34) v_Ba_N> = $ball_v"
# B named: P (declared without a frame) taken as fixed in B
has "-> (37) v_P_N> = $ball_v"
has "-> (38) a_P_N> = $ball_a"
has "-> (41) v_P_N> = $ball_v"
# the declaration wins over a position that moves on B (no s'), with the warning of 4.2
has "-> (44) v_Pw_N> = x'*Nx> + s*th'*Cy>"
# a point of a frame fixed in B (not oriented in B) is welded to B: B's two-point formula
has "-> (50) v_Dp_N> = $ball_v"
grep -qF "w.mg:17:20: warning: 'Pw' is welded to 'B' but p_Bcm_Pw> changes in 'B'; declare Pw without a frame if it moves on B" w.err \
    || { echo "FAIL: the warning for Pw"; cat w.err; fail=1; }
[ "$(grep -c 'warning' w.err)" = 1 ] || { echo "FAIL: one warning expected"; cat w.err; fail=1; }
[ $fail = 0 ] && echo "ok   welded rule: 10 responses and the warning"
exit $fail
