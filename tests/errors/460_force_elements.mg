% language.md 5.1: torque dampers on a frame or body from another, rate exponents positive and
% numeric where units are checked, coefficients of the dimension the exponent gives
NewtonianFrame N
RigidBody B
Particle  Q
Variable  q''
Constant  c = 1 N*m*s/rad
B.RotateZ( N, q )
Q.AddTorqueDamper( N, c )
B.AddTorqueDamper( B, c )
B.AddTorqueDamper( N, c, -1 )
B.AddTorqueDamper( N, c, q )
B.AddTorqueDamper( N, 1 N*m, 2 )
Q.Translate( No, 0> )
Q.AddForceDamper( No, 2 N*s/m, 2 )
E = Q.GetForceSpringPotentialEnergy()
