NewtonianFrame N
Particle Q
Constant Tm = 2 s
Q.Translate( No, Tm*Nx> )
