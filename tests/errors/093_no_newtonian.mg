Particle Q
v = Q.GetVelocity(N)
