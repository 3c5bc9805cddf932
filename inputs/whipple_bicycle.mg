% The Whipple bicycle of the benchmark of Meijaard, Papadopoulos, Ruina and Schwab (2007),
% "Linearized dynamics equations for the balance and steer of a bicycle: a benchmark and review",
% Proc. R. Soc. A 463, 1955-1982: its Table 1 parameters, nonlinear, by Kane's method.
% Four rigid bodies: rear wheel R, rear frame with the rider B, front frame (fork and handlebar) H,
% front wheel F.  Both wheels are knife edges that roll without slip on flat, level ground.
%
% Frames: N is the paper's global frame, Nx> forward, Ny> to the right, Nz> DOWN, No on the
% ground, so gravity is +g*Nz> and heights are negative z.  Every angle has the paper's sign:
%   psi     yaw of the rear frame (about Nz>, positive turning right)          frame A
%   phi     lean of the rear frame (about Ax>, positive leaning right)          frame L
%   thetaB  pitch of the rear frame (about Ly>, the rear axle)                 frame B
%   delta   steer of H relative to B, about the steer axis Ez> (pointing down, positive right)
%   thetaR, thetaF  rotation of each wheel relative to its frame, about its axle; forward
%           rolling has thetaR' < 0 (the paper's v = -rR*thetaR')
%   x, y    the rear contact point P on the ground
% The coordinates are measured from the paper's reference configuration (upright, straight,
% steer 0), where B and H have the axes of N, so Table 1's positions and inertias, which the paper
% gives in global axes there, are entered as they stand.  There the pitch that keeps the front
% wheel on the ground is thetaB = 0; off upright SolveSetInput finds it (below).
% Speeds: 3 independent (phi', delta', thetaR'); 5 dependent, from the rolling constraints:
% x', y' (rear wheel), psi', thetaB', thetaF' (front wheel, 2 nonholonomic constraints and the
% front contact height, differentiated).  11 states: 8 coordinates and 3 speeds.
NewtonianFrame N
RigidFrame     A, L                           % heading (yaw) frame, lean frame
RigidFrame     E                              % steer axis frame, fixed in B: Ez> along the steer axis
RigidBody      R, B, H, F                     % rear wheel, rear frame + rider, front frame, front wheel
Point          P()                            % the rear contact point, on the ground
Point          SG( B )                        % where the steer axis meets the ground (reference configuration)
Point          CR( R ), CF( F )               % the points of the wheels that touch the ground
%
% ---- Table 1 (SI) ----
Constant       w = 1.02 m                     % wheelbase
Constant       c = 0.08 m                     % trail
Constant       lambda = pi/10 rad             % steer axis tilt from the vertical (18 degrees)
Constant       g = 9.81 m/s^2
Constant       rR = 0.3 m, rF = 0.35 m        % wheel radii
Constant       xB = 0.3 m, zB = -0.9 m        % mass centre of B from the rear contact, reference configuration
Constant       xH = 0.9 m, zH = -0.7 m        % mass centre of H
Constant       v = 4.6 m/s                    % forward speed at the start
% Wheels: symmetric about their axles, so their inertia is constant in the frame that carries the
% axle too (B, H), which keeps the wheel angles out of the equations.
R.SetMassInertia( mR = 2 kg, Rcm, B, IRxx = 0.0603 kg*m^2, IRyy = 0.12 kg*m^2, IRxx )
F.SetMassInertia( mF = 3 kg, Fcm, H, IFxx = 0.1405 kg*m^2, IFyy = 0.28 kg*m^2, IFxx )
% Rear frame: products in mgc's order xy, yz, zx; IBxz is the matrix element Bx>.I.Bz> (the paper's)
B.SetMassInertia( mB = 85 kg, IBxx = 9.2 kg*m^2, IByy = 11 kg*m^2, IBzz = 2.8 kg*m^2, 0, 0, IBxz = 2.4 kg*m^2 )
%
% ---- orientations ----
Variable       x'', y'', psi'', phi'', thetaB'', delta'', thetaR'', thetaF''
A.RotateZ( N, psi )
L.RotateX( A, phi )
B.RotateY( L, thetaB )
R.RotateY( B, thetaR )
E.RotateY( B, lambda )                        % Ez> = sin(lambda)*Bx> + cos(lambda)*Bz>: down the steer axis
H.RotateZ( E, delta )
F.RotateY( H, thetaF )
% H's axes are tilted by lambda from B's; Hx0> and Hz0> are the vectors fixed in H that are Bx> and
% Bz> when delta = 0: the global axes of the reference configuration, in which Table 1 gives H.
Hx0> = cos(lambda)*Hx> + sin(lambda)*Hz>
Hz0> = -sin(lambda)*Hx> + cos(lambda)*Hz>
Constant       IHxx = 0.05892 kg*m^2, IHyy = 0.06 kg*m^2, IHzz = 0.00708 kg*m^2, IHxz = -0.00756 kg*m^2
H.SetMassInertia( mH = 4 kg, IHxx*Hx0>*Hx0> + IHyy*Hy>*Hy> + IHzz*Hz0>*Hz0> + IHxz*(Hx0>*Hz0> + Hz0>*Hx0>) )
%
% ---- positions (reference configuration: Rcm at (0, 0, -rR), Fcm at (w, 0, -rF), SG at (w + c, 0, 0)) ----
P.Translate( No, x*Nx> + y*Ny> )
Rcm.Translate( P, -rR*Lz> )                   % the rear wheel's centre, above P in the wheel's plane
Bcm.Translate( Rcm, xB*Bx> + (zB + rR)*Bz> )
SG.Translate( Rcm, (w + c)*Bx> + rR*Bz> )     % a point of the steer axis
Hcm.Translate( SG, (xH - w - c)*Hx0> + zH*Hz0> )
Fcm.Translate( SG, -c*Hx0> - rF*Hz0> )        % the front wheel's centre
% Contact points: from each wheel's centre, the radius in the wheel's plane that points most
% downward.  For the rear wheel that is Lz>.  For the front wheel it is the part of Nz>
% perpendicular to its axle Hy>, normalized.  Each is the wheel's material point there: v = v_cm +
% w x r (the two-point formula of the wheel, language.md 4.2).  CF's radius moves on F as F turns,
% so F is named: with P and O welded to F by their declarations alone, mgc would warn.
CR.SetPositionVelocity( Rcm, rR*Lz> )
CF.SetPositionVelocity( Fcm, rF*( Nz> - Dot(Nz>, Hy>)*Hy> )/sqrt( 1 - Dot(Nz>, Hy>)^2 ), F )
FrontHeight = Dot( CF.GetPosition(No), Nz> )  % the configuration constraint: 0 when F touches the ground
%
% ---- rolling without slip: 5 equations for the 5 dependent speeds ----
% The rear wheel: its contact point has no horizontal velocity (its vertical velocity is 0 already).
% The front wheel: its contact point has no velocity; the vertical row is the front contact height
% differentiated (FrontHeight' = Dot(v_CF_N>, Nz>), since the rim is horizontal where it touches).
% Any order of the rows gives the same solution (issue 25): mgc orders the unknowns by the blocks
% of the coefficient matrix and solves each block by Cramer's rule, dividing only by factors of
% its determinant, which is not 0 wherever the wheels touch the ground (docs/language-choices.md,
% "Solve and SolveDt"); two statements (the rear rows for x', y', then the front rows) solve
% the same.
Roll[1] = Dot( CR.GetVelocity(N), Nx> )       % rear wheel
Roll[2] = Dot( CR.GetVelocity(N), Ny> )
Roll[3] = Dot( CF.GetVelocity(N), Ay> )       % front wheel: lateral
Roll[4] = Dot( CF.GetVelocity(N), Az> )       %              vertical (FrontHeight')
Roll[5] = Dot( CF.GetVelocity(N), Ax> )       %              longitudinal
% The statements that end with ';' print no response under mgc --echo: written out, the
% responses of this SolveDt, of Kane's equations and of KE are megabytes each (without the ';'
% they are printed with named subexpressions z1, z2, ... as 11.1 says: 327 KB in all).
SolveDt( Roll, x', y', psi', thetaB', thetaF' );
%
% ---- Kane's equations for phi', delta', thetaR' ----
System.AddForceGravity( g*Nz> )
Kane = System.GetDynamicsKane();
%
% ---- quantities to watch ----
KE = System.GetKineticEnergy();
PE = System.GetForceGravityPotentialEnergy( g*Nz>, No )
Energy = KE + PE;                             % conserved: no slip, no friction, no input
Speed = Dot( P.GetVelocity(N), Ax> )          % forward speed of the rear contact, -rR*(thetaR' + thetaB')
%
% ---- linear analysis (issue 24): the paper's M q'' + v*C1 q' + (g*K0 + v^2*K2) q = 0, q = [phi; delta] ----
% Kane's equations linearized about the upright straight run at forward speed v: lean, steer
% and their rates 0, the rear wheel turning at thetaR' = -v/rR; the pitch thetaB is 0 to first
% order (the front contact height depends on phi and delta only at second order), the yaw,
% the position and the wheel angles do not enter.  The first two equations are the lean and
% steer ones; the third (thetaR') is decoupled to first order.
Lin = Linearize( Kane, phi = 0, delta = 0, thetaB = 0, psi = 0, thetaR = 0, thetaF = 0, phi' = 0, delta' = 0, thetaR' = -v/rR, phi'' = 0, delta'' = 0, thetaR'' = 0 );
LeanSteer = Lin[1:2];
M = D( LeanSteer, [phi'', delta''] );          % the mass matrix
C1 = D( D( LeanSteer, [phi', delta'] ), v );   % the damping-like matrix is v*C1
K = D( LeanSteer, [phi, delta] );              % the stiffness matrix, g*K0 + v^2*K2
K0 = D( K, g );
K2 = D( D( K, v ), v )/2;
SetDigits( 15 )                               % to read them to the digits of the paper's table
Echo( EvaluateToNumber( M ), EvaluateToNumber( C1 ), EvaluateToNumber( K0 ), EvaluateToNumber( K2 ) )
% The state matrix of [phi; delta; phi'; delta'] and its eigenvalues at a few speeds (a column
% when they are all real, else rows of real and imaginary parts): the upright run is stable where
% every real part is negative, between the paper's weave and capsize speeds, 4.292382536341 and
% 6.024262015388 m/s.
A = [GetZeroMatrix(2), GetIdentityMatrix(2); -GetInverse(M)*K, -v*GetInverse(M)*C1];
Eig0 = GetEigen( EvaluateAtInput( A, v = 0 m/s ) )
Eig2 = GetEigen( EvaluateAtInput( A, v = 2 m/s ) )
Eig5 = GetEigen( EvaluateAtInput( A, v = 5 m/s ) )
Eig8 = GetEigen( EvaluateAtInput( A, v = 8 m/s ) )
Weave1 = GetEigen( EvaluateAtInput( A, v = 4.2923 m/s ) )
Weave2 = GetEigen( EvaluateAtInput( A, v = 4.2924 m/s ) )
Capsize1 = GetEigen( EvaluateAtInput( A, v = 6.0242 m/s ) )
Capsize2 = GetEigen( EvaluateAtInput( A, v = 6.0243 m/s ) )
SetDigits( 7 )
%
% ---- initial values: upright straight run at speed v, with the lean rate of the paper's
% figure 5 (0.5 rad/s); at 4.6 m/s the bicycle is self-stable and rights itself ----
Input          x = 0 m, y = 0 m, psi = 0 deg, phi = 0 deg, delta = 0 deg, thetaR = 0 deg, thetaF = 0 deg
Input          phi' = 0.5 rad/s, delta' = 0 rad/s, thetaR' = EvaluateToNumber( -v/rR )
% the pitch that puts the front wheel on the ground (0 upright; solved again for any --set of phi or delta)
SolveSetInput( FrontHeight, thetaB = 0 deg )
Input          tFinal = 5 s, tStep = 0.01 s, absError = 1.0E-10, relError = 1.0E-10
Output         t s, phi deg, delta deg, Speed m/s, Energy J, FrontHeight m
ODE( Kane, phi'', delta'', thetaR'' )  whipple_bicycle
