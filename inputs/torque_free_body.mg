% A torque-free asymmetric rigid body in body-XYZ angles (Euler's equations by Kane's method).
% Started spinning near its intermediate axis By> it flips; near its major axis Bz> it does not.
% The initial attitude puts the intermediate axis along Nx>, so that the angles stay away from
% q2 = 90 deg during the flip (for the major axis: q3 = 0 and a spin wz about Bz> = Nz>).
NewtonianFrame N
RigidBody      B
B.SetMassInertia( mB = 2 kg, Ixx = 1 kg*m^2, Iyy = 2 kg*m^2, Izz = 3 kg*m^2 )
Variable       wx', wy', wz'                  % measures of w_B_N> along Bx>, By>, Bz>
Variable       q1', q2', q3'                  % body-XYZ angles of B in N
B.SetAngularVelocity( N, wx*Bx> + wy*By> + wz*Bz> )
B.SetRotationMatrixODE( N, BodyXYZ, q1, q2, q3 )
Bcm.SetVelocityAcceleration( N, 0> )
SetGeneralizedSpeed( wx, wy, wz )
Kane = System.GetDynamicsKane()
Solve( Kane, wx', wy', wz' )
H> = B.GetAngularMomentum( Bcm )
Hx = Dot( H>, Nx> );  Hy = Dot( H>, Ny> );  Hz = Dot( H>, Nz> )
KE = B.GetKineticEnergy()
ByNx = Dot( By>, Nx> );  BzNz = Dot( Bz>, Nz> )
Constant       Hx0, Hy0, Hz0, KE0             % their values at the start
HDrift = sqrt( (Hx-Hx0)^2 + (Hy-Hy0)^2 + (Hz-Hz0)^2 ) / sqrt( Hx0^2 + Hy0^2 + Hz0^2 )
KEDrift = (KE - KE0)/KE0
Input  q1 = 0 deg, q2 = 0 deg, q3 = 90 deg       % By> = -Nx>
Input  wx = 0.01 rad/s, wy = -2 rad/s, wz = 0.01 rad/s
Input  Hx0 = EvaluateToNumber( Hx ), Hy0 = EvaluateToNumber( Hy ), Hz0 = EvaluateToNumber( Hz )
Input  KE0 = EvaluateToNumber( KE )
Input  tFinal = 20 s, tStep = 0.01 s, absError = 1.0E-14, relError = 1.0E-12
Output t s, HDrift noUnits, KEDrift noUnits, ByNx noUnits, BzNz noUnits, q2 deg, Hx kg*m^2/s, KE J
ODE()  torque_free_body
