% Corpus 4: a double pendulum of two uniform rods by Kane's method, with generalized speeds
% other than q': uA and uB are the absolute angular velocities of the rods.
NewtonianFrame N
RigidBody      A, B
Constant       LA = 1.0 m, LB = 0.7 m, g = 9.81 m/s^2
A.SetMassInertia( mA = 2 kg, 0, mA*LA^2/12, mA*LA^2/12 )
B.SetMassInertia( mB = 1.5 kg, 0, mB*LB^2/12, mB*LB^2/12 )
Variable       qA', qB', uA', uB'
SetGeneralizedSpeeds( uA, uB )
qA' = uA
qB' = uB - uA
A.RotateZ( N, qA )
B.RotateZ( A, qB )
Ao.Translate( No, 0> )
Acm.Translate( Ao, LA/2*Ax> )
Bo.Translate( Ao, LA*Ax> )
Bcm.Translate( Bo, LB/2*Bx> )
System.AddForceGravity( -g*Ny> )
Kane = System.GetDynamicsKane()
Solve( Kane, uA', uB' )
KE = System.GetKineticEnergy()
PE = System.GetForceGravityPotentialEnergy( -g*Ny>, No )
Constant       E0
Drift = KE + PE - E0
Input  qA = 100 deg, uA = 0 rad/s, qB = -30 deg, uB = 2 rad/s
Input  E0 = EvaluateToNumber( KE + PE )
Input  tFinal = 10 s, tStep = 0.01 s, absError = 1.0E-12, relError = 1.0E-12
Output t s, qA deg, qB deg, KE J, Drift J
ODE()  double_pendulum_rods
