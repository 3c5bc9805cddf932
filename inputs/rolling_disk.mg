% A thin disk D of radius R rolling without slip on the horizontal plane of Nx> and Ny>.
% Heading q1 (frame A), lean q2 (frame L), spin q3 (D); (x, y) is where it touches the ground.
NewtonianFrame N
RigidFrame     A, L
RigidBody      D
Point          P()                            % the contact point on the ground
Point          C( D )                         % the point of D that touches the ground
Constant       R = 0.3 m, g = 9.81 m/s^2
D.SetMassInertia( m = 2 kg, m*R^2/4, m*R^2/2, m*R^2/4 )   % symmetric about its axle Dy>
Variable       q1'', q2'', q3'', x', y'
A.RotateZ( N, q1 )
L.RotateX( A, q2 )
D.RotateY( L, q3 )
SetGeneralizedSpeed( q1', q2', q3' )
P.Translate( No, x*Nx> + y*Ny> )
Dcm.Translate( P, R*Lz> )
C.SetPositionVelocity( Dcm, -R*Lz> )
Roll[1] = Dot( C.GetVelocity(N), Nx> )         % no slip: the contact point of D is at rest
Roll[2] = Dot( C.GetVelocity(N), Ny> )
SolveDt( Roll, x', y' )
System.AddForceGravity( -g*Nz> )
Kane = System.GetDynamicsKane()
% steady turning: the spin w3 that keeps the lean constant at a given heading rate and lean
Variable       w3
Steady = Evaluate( Kane[2], q1'' = 0, q2'' = 0, q3'' = 0, q2' = 0, q3' = w3 )
Solve( Steady, w3 )
Solve( Kane, q1'', q2'', q3'' )
KE = System.GetKineticEnergy()
PE = System.GetForceGravityPotentialEnergy( -g*Nz>, P )
Constant       E0, yc, rho
Drift = KE + PE - E0
SlipX = Dot( C.GetVelocity(N), Nx> );  SlipY = Dot( C.GetVelocity(N), Ny> )
OffCircle = sqrt( x^2 + (y - yc)^2 ) - rho
Input  q1 = 0 deg, q2 = 20 deg, q3 = 0 deg, x = 0 m, y = 0 m, q1' = 1 rad/s, q2' = 0 rad/s
Input  q3' = EvaluateToNumber( w3 )
Input  E0 = EvaluateToNumber( KE + PE ), yc = EvaluateToNumber( R*w3/q1' ), rho = EvaluateToNumber( abs(R*w3/q1') )
Input  tFinal = 10 s, tStep = 0.01 s, absError = 1.0E-14, relError = 1.0E-12
Output t s, x m, y m, q2 deg, KE J, Drift J, SlipX m/s, SlipY m/s, OffCircle m
ODE()  rolling_disk
