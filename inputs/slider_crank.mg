% A slider-crank: crank A (length La) hinged at No, connecting rod B (length Lb), slider S on
% the Nx> axis.  The loop is closed at the velocity level: the time derivative of the loop
% equations gives the dependent speeds q2' and x'; q1, q2 and x are all integrated.
NewtonianFrame N
RigidBody      A, B
Particle       S
Constant       La = 0.1 m, Lb = 0.3 m, g = 9.81 m/s^2
A.SetMassInertia( mA = 1 kg, 0, mA*La^2/12, mA*La^2/12 )
B.SetMassInertia( mB = 2 kg, 0, mB*Lb^2/12, mB*Lb^2/12 )
S.SetMass( mS = 0.5 kg )
Variable       q1'', q2'', x''
A.RotateZ( N, q1 )
B.RotateZ( N, q2 )
Ao.Translate( No, 0> )
Acm.Translate( Ao, La/2*Ax> )
Bo.Translate( Ao, La*Ax> )
Bcm.Translate( Bo, Lb/2*Bx> )
S.Translate( No, x*Nx> )
Loop> = La*Ax> + Lb*Bx> - x*Nx>                 % from No round the loop back to No: zero
Loop[1] = Dot( Loop>, Nx> )
Loop[2] = Dot( Loop>, Ny> )
SolveDt( Dt(Loop), q2', x' )
SetGeneralizedSpeed( q1' )
System.AddForceGravity( -g*Ny> )
Kane = System.GetDynamicsKane()
Solve( Kane, q1'' )
ResX = Dot( Loop>, Nx> );  ResY = Dot( Loop>, Ny> )
Input  q1 = 30 deg, q1' = 5 rad/s
Input  q2 = EvaluateToNumber( -asin( La*sin(q1)/Lb ) ), x = EvaluateToNumber( La*cos(q1) + Lb*cos(q2) )
Input  tFinal = 10 s, tStep = 0.01 s, absError = 1.0E-12, relError = 1.0E-12
Output t s, q1 deg, q2 deg, x m, ResX m, ResY m
ODE()  slider_crank
