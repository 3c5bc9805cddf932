% Torque-free rigid body (a satellite): body-fixed angular-velocity measures wx, wy, wz, the
% orientation from SetRotationMatrixODE with BodyXYZ angles; a frame C rotated with
% Rotate( N, BodyXYZ, q1, q2, q3 ) by the same angles must have the same angular velocity.
% Kinetic energy and the magnitude of the angular momentum are conserved.
NewtonianFrame N
RigidBody B
RigidFrame C
Variable wx', wy', wz', q1', q2', q3'
B.SetMassInertia( m = 10 kg, Ixx = 1 kg*m^2, Iyy = 2 kg*m^2, Izz = 3 kg*m^2 )
Bcm.Translate( No, 0> )
B.SetAngularVelocity( N, wx*Bx> + wy*By> + wz*Bz> )
B.SetRotationMatrixODE( N, BodyXYZ, q1, q2, q3 )
C.Rotate( N, BodyXYZ, q1, q2, q3 )
SetGeneralizedSpeed( wx, wy, wz )
Dynamics = System.GetDynamicsKane()
FactorQuadratic( Dynamics, wx, wy, wz )
Euler = Explicit( Dynamics )
H> = B.GetAngularMomentum( Bcm )
Hs[1] = Dot( H>, Bx> ) * Bx>
Hs[2] = Dot( H>, By> ) * By>
HN = Express( Hs, N )
KE = System.GetKineticEnergy()
Hmag = GetMagnitude( H> )
Diff = GetMagnitudeSquared( C.GetAngularVelocity(N) - B.GetAngularVelocity(N) )
Input wx = 0.1 rad/s, wy = 2 rad/s, wz = 0.2 rad/s, q1 = 0.1 rad, q2 = 0.2 rad, q3 = 0.3 rad
Input tFinal = 5 s, tStep = 1 s, absError = 1.0E-10, relError = 1.0E-10
Output t s, KE J, Hmag kg*m^2/s, Diff rad^2/s^2
ODE( Dynamics, wx', wy', wz' ) spinning_body_ode
