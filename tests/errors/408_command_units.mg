NewtonianFrame N
Particle Bob, P2
Variable x'', y''
Bob.SetMass( mB = 1 kg )
P2.SetMass( m2 = 1 kg )
Bob.Translate( No, x*Nx> )
P2.Translate( No, y*Ny> )
Constant g = 9.81 m/s, k = 800 N, c = 8 N/m, Ln = 2 s
Bob.AddForceGravity( -g*Ny> )
P2.AddForceSpring( Bob, k )
P2.AddForceDamper( Bob, c )
P2.AddForceSpring( Bob, 800 N/m, Ln )
RigidBody B
B.SetMassInertia( mBB = 1 kg, 1 kg*m^2, 1 kg*m^2, 1 kg*m^2 )
B.AddTorque( c*Nz> )
RigidBody D
D.SetMassInertia( mD = 2 kg, 1 kg*m^2, 1 kg*m, 2 kg*m^2 )
P2.AddForceSpring( Bob, 800 N, 1 m )
PE = System( Bob, P2 ).GetForceGravityPotentialEnergy( -g*Ny>, No )
D.SetInertia( Dcm, k, k, k )
