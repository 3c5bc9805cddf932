% A two-link robot arm in a vertical plane whose end point Q is driven round a circle
% (language.md 6.1, prescribed motion).  The joint angles follow from the circle by inverse
% kinematics, SetDt gives them and their rates and accelerations as functions of t, and the
% rows of Kane's equations that the prescribed speeds qA', qB' keep (GetGeneralizedForce and
% GetGeneralizedEffectiveForce) give the joint torques the motion needs (inverse dynamics).
% No state is integrated: the program steps t from tInitial to tFinal.
NewtonianFrame N
RigidBody      A, B                          % uniform rods: the upper arm and the forearm
Point          Q(B)                          % the end point, at the tip of B
Constant       LA = 0.5 m, LB = 0.4 m, g = 9.81 m/s^2
Constant       xc = 0.5 m, yc = 0.2 m        % the circle's centre, in the plane of Nx>, Ny>
Constant       R = 0.15 m, w = 2 rad/s       % its radius, and the rate Q goes round it
A.SetMassInertia( mA = 3 kg, 0, mA*LA^2/12, mA*LA^2/12 )
B.SetMassInertia( mB = 2 kg, 0, mB*LB^2/12, mB*LB^2/12 )
Variable       qA'', qB''                    % the shoulder angle, and the elbow's relative to A
Variable       TA, TB                        % the joint torques, to be found
A.RotateZ( N, qA )
B.RotateZ( A, qB )
Ao.Translate( No, 0> )                       % the shoulder
Acm.Translate( Ao, LA/2*Ax> )
Bo.Translate( Ao, LA*Ax> )                   % the elbow
Bcm.Translate( Bo, LB/2*Bx> )
Q.Translate( Bo, LB*Bx> )
System.AddForceGravity( -g*Ny> )
A.AddTorque( N, TA*Nz> )                     % the shoulder motor, on A from N
B.AddTorque( A, TB*Nz> )                     % the elbow motor, on B from A
% ---- the prescribed motion: Q at (X, Y) on the circle, the elbow on one side ----
X = xc + R*cos(w*t)
Y = yc + R*sin(w*t)
SetDt( qB = acos( (X^2 + Y^2 - LA^2 - LB^2) / (2*LA*LB) ) )
SetDt( qA = atan2( Y, X ) - atan2( LB*sin(qB), LA + LB*cos(qB) ) )
% ---- inverse dynamics: the rows of Kane's equations for the prescribed speeds qA', qB' (they
% stay generalized speeds, 6.1), generalized inertia minus active forces, solved for the torques
% (System.GetDynamicsKane() gives the same rows) ----
Fr = System.GetGeneralizedForce()               % the active forces: the torques and gravity
Fstar = System.GetGeneralizedEffectiveForce()   % the inertia terms
Solve( Fstar - Fr, TA, TB )
% ---- what the program checks: Q on its circle, at its place and speed ----
px = Dot( Q.GetPosition(No), Nx> )
py = Dot( Q.GetPosition(No), Ny> )
OffCircle = sqrt( (px - xc)^2 + (py - yc)^2 ) - R
Ex = px - X
Ey = py - Y
EVx = Dot( Q.GetVelocity(N), Nx> ) - Dt( X )
EVy = Dot( Q.GetVelocity(N), Ny> ) - Dt( Y )
Input  tFinal = 3.14159 s, tStep = 0.05 s, absError = 1.0E-12, relError = 1.0E-12
Output t s, qA deg, qB deg, TA N*m, TB N*m, OffCircle m, Ex m, Ey m, EVx m/s, EVy m/s
ODE()  robot_arm_circle
