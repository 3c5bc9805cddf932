% Problem 12.2: which objects have kinetic energy K and translational momentum L in N?
NewtonianFrame N
Particle       Q1, Q2
Point          Tip( N )
Q1.SetMass( m1 = 2 kg )
Q2.SetMass( m2 = 3 kg )
Variable       x'', y''
Q1.Translate( No, x*Nx> )
Q2.Translate( Q1, y*Ny> )
K1 = Q1.GetKineticEnergy()                    % a particle
L1> = Q1.GetLinearMomentum()
KS = System( Q1, Q2 ).GetKineticEnergy()      % a set of particles
LS> = System( Q1, Q2 ).GetLinearMomentum()
K = System.GetKineticEnergy()                 % the whole system
L> = System.GetLinearMomentum()
