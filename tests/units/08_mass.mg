NewtonianFrame N
Particle Q
Constant L = 2 m
Q.SetMass( L )
