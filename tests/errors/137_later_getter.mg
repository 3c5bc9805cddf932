% language.md 7.8: GetForceSpringPotentialEnergy, GetGeneralizedMomentum, GetInertiaMatrix are LATER
NewtonianFrame N
Particle Q
Q.SetMass( m = 1 kg )
I = Q.GetForceSpringPotentialEnergy()
