NewtonianFrame N
Particle Bob
Variable x''
Bob.Translate(No, x*Nx>)
K = Bob.GetKineticEnergy()
