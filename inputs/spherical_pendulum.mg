% Spherical pendulum: a particle on a massless rod of length L hung from No.
% Conservative: its energy K + U is constant.
NewtonianFrame N
RigidFrame     A, B
Particle       Q
Q.SetMass( m = 2 kg )
Constant       L = 1.5 m, g = 9.81 m/s^2
Variable       q1'', q2''
A.RotateZ( N, q1 )                            % azimuth about the vertical Nz>
B.RotateY( A, q2 )                            % polar angle from the downward vertical
Q.Translate( No, -L*Bz> )
System.AddForceGravity( -g*Nz> )
Kane = System.GetDynamicsKane()
Solve( Kane, q1'', q2'' )
KE = System.GetKineticEnergy()
PE = System.GetForceGravityPotentialEnergy( -g*Nz>, No )
Energy = KE + PE
Constant       E0                             % the energy at the start
Drift = (Energy - E0)/E0
Input  q1 = 0 deg, q1' = 1.2 rad/s, q2 = 40 deg, q2' = 0 rad/s
Input  E0 = EvaluateToNumber( Energy )
Input  tFinal = 20 s, tStep = 0.01 s, absError = 1.0E-14, relError = 1.0E-12
Output t s, q1 deg, q2 deg, KE J, Energy J, Drift noUnits
ODE()  spherical_pendulum
