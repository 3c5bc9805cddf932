% A double pendulum of two uniform rods A and B, hinged at No and at the end of A (Lagrange).
NewtonianFrame N
RigidBody      A, B
Constant       LA = 1.0 m, LB = 0.7 m, g = 9.81 m/s^2
A.SetMassInertia( mA = 2 kg, 0, mA*LA^2/12, mA*LA^2/12 )     % a thin rod along Ax>
B.SetMassInertia( mB = 1.5 kg, 0, mB*LB^2/12, mB*LB^2/12 )   % a thin rod along Bx>
Variable       qA'', qB''
A.RotateZ( N, qA )
B.RotateZ( A, qB )
Ao.Translate( No, 0> )                         % the hinge of A
Acm.Translate( Ao, LA/2*Ax> )
Bo.Translate( Ao, LA*Ax> )                     % the hinge of B, at the end of A
Bcm.Translate( Bo, LB/2*Bx> )
U = System.GetForceGravityPotentialEnergy( -g*Ny>, No )
Lag = System.GetDynamicsLagrange( SystemPotential = U )
Solve( Lag, qA'', qB'' )
KE = System.GetKineticEnergy()
PE = System.GetForceGravityPotentialEnergy( -g*Ny>, No )
Constant       E0
Drift = KE + PE - E0
Input  qA = 100 deg, qA' = 0 rad/s, qB = -30 deg, qB' = 2 rad/s
Input  E0 = EvaluateToNumber( KE + PE )
Input  tFinal = 20 s, tStep = 0.01 s, absError = 1.0E-14, relError = 1.0E-12
Output t s, qA deg, qB deg, KE J, Drift J
ODE()  double_pendulum_lagrange
