NewtonianFrame N
Particle Q
Q.Translate(N, Nx>)
