% A four-bar linkage (a crank-rocker) with loop-closure constraints.
%   No ---- ground link L1 ---- Q       crank A (No to Ae), coupler B (Ae to Be), rocker C (Q to Be).
% The crank carries a particle at its tip and swings under gravity; the coupler and the rocker
% are massless, so they carry no force and the crank is a simple pendulum.  The angles qB and
% qC of the coupler and the rocker follow from the loop closure, which is integrated as its
% second derivative with Baumgarte stabilization (constant b), so that numerical drift decays.
NewtonianFrame N
RigidFrame     A, B, C                        % crank, coupler, rocker (angles from Nx>)
Point          Q( N ), Ae( A ), Be( B )       % the rocker's ground pivot, the ends of A and B
Constant       L1 = 0.4 m, LA = 0.1 m, LB = 0.35 m, LC = 0.3 m, g = 9.81 m/s^2
Constant       b = 20 1/s                     % constraint stabilization: errors decay like exp(-b t)
Variable       qA'', qB'', qC''
A.RotateZ( N, qA );   B.RotateZ( N, qB );   C.RotateZ( N, qC )
Q.SetPosition( No, L1*Nx> )
Ae.SetPosition( No, LA*Ax> )
Be.SetPosition( Ae, LB*Bx> )
% loop closure: the coupler's end Be is also the end of the rocker, LC from Q along Cx>
LoopV> = Be.GetPosition( No ) - ( L1*Nx> + LC*Cx> )
Loop[1] = Dot( LoopV>, Nx> )
Loop[2] = Dot( LoopV>, Ny> )
% the crank: a pendulum, gravity along -Ny>
qA'' = -g/LA*cos( qA )
% the rocker and the coupler: Loop'' + 2 b Loop' + b^2 Loop = 0
Zero = DtDt( Loop ) + 2*b*Dt( Loop ) + b^2*Loop
% consistent initial values: the angles and their rates that close the loop (solved at start)
SolveSetInput( [Loop; Dt(Loop)], qB = 30 deg, qC = 80 deg, qB' = 0 rad/s, qC' = 0 rad/s )
Input          qA = 60 deg, qA' = 0 rad/s
Input          tFinal = 2 sec, tStep = 0.01 sec, absError = 1.0E-12, relError = 1.0E-12
Output         t sec, qA deg, qB deg, qC deg, Loop[1] m, Loop[2] m
ODE( Zero, qB'', qC'' )  correct/fourbar
% a perturbed start: the loop misses by Dp along Nx>, and a stronger stabilization pulls it shut
Constant       Dp = 2 mm
SolveSetInput( [Loop[1] - Dp; Loop[2]; Dt(Loop)], qB = 30 deg, qC = 80 deg, qB' = 0 rad/s, qC' = 0 rad/s )
Input          b := 40 1/s
ODE( Zero, qB'', qC'' )  perturbed/fourbar
