% A thin disk D of radius R rolling without slip on the horizontal plane of Nx> and Ny>,
% written for an animation viewer (MGView): Animate(N, No, D) adds the table
% rolling_disk_animate.2 with the position of the disk's center Do from No and the rotation
% matrix N_D (N_D[i,j] = Dot(Ni>, Dj>)) at every print time, and rolling_disk_animate.in, the
% record of the inputs.  Heading q1 (frame A), lean q2 (frame L), spin q3 (D).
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
Do.Translate( P, R*Lz> )                      % the center of the disk ...
Dcm.Translate( Do, 0> )                       % ... is its mass center
C.SetPositionVelocity( Do, -R*Lz> )
Roll[1] = Dot( C.GetVelocity(N), Nx> )        % no slip: the contact point of D is at rest
Roll[2] = Dot( C.GetVelocity(N), Ny> )
SolveDt( Roll, x', y' )
System.AddForceGravity( -g*Nz> )
Solve( System.GetDynamicsKane(), q1'', q2'', q3'' )
Input  q1 = 0 deg, q2 = 20 deg, q3 = 0 deg, x = 0 m, y = 0 m, q1' = 1 rad/s, q2' = 0 rad/s, q3' = 8 rad/s
Input  tFinal = 2 s, tStep = 0.02 s, absError = 1.0E-10, relError = 1.0E-10
% the center and one entry of N_D, to compare with the animation table
Output t s, Dot(Do.GetPosition(No), Nx>) m, Dot(Do.GetPosition(No), Ny>) m, Dot(Do.GetPosition(No), Nz>) m, Dot(Nx>, Dy>)
Animate( N, No, D )
ODE()  rolling_disk_animate
