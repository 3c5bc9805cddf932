NewtonianFrame N
Particle Bob
v> = Bob.GetVelocity(N)
