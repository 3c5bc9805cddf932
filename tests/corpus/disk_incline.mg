% Corpus 6: a uniform disk rolling without slip down an incline at angle beta (Kane's method,
% the rolling constraint built into the kinematics). x'' = 2/3*g*sin(beta), and the friction
% force that keeps it rolling is -m*g*sin(beta)/3 along the incline.
NewtonianFrame N
RigidFrame     A
RigidBody      D
Constant       g = 9.81 m/s^2, R = 0.2 m, beta = 25 deg
D.SetMassInertia( m = 2 kg, m*R^2/4, m*R^2/4, m*R^2/2 )
Variable       x''
A.RotateNegativeZ( N, beta )
D.RotateZ( A, -x/R )
Dcm.Translate( No, x*Ax> + R*Ay> )
System.AddForceGravity( -g*Ny> )
Kane = System.GetDynamicsKane()
Solve( Kane, x'' )
Ff = m*Dot( Dcm.GetAcceleration(N), Ax> ) - m*g*Dot( -Ny>, Ax> )
Constant       x0 = 0 m, v0 = 0.5 m/s
ErrX = x - (x0 + v0*t + g*sin(beta)/3*t^2)
ErrFf = Ff + m*g*sin(beta)/3
KE = System.GetKineticEnergy()
PE = System.GetForceGravityPotentialEnergy( -g*Ny>, No )
Constant       E0
Drift = KE + PE - E0
Input  x = 0 m, x' = 0.5 m/s, E0 = EvaluateToNumber( KE + PE )
Input  tFinal = 3 s, tStep = 0.05 s, absError = 1.0E-12, relError = 1.0E-12
Output t s, x m, ErrX m, ErrFf N, Drift J
ODE()  disk_incline
