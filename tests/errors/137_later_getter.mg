% language.md 7.8: GetGeneralizedMomentum is LATER, also of a particle (GetForceSpringPotentialEnergy,
% which this case used to show, is CORE now: 5.1, and 460_force_elements shows its usage message)
NewtonianFrame N
Particle Q
Q.SetMass( m = 1 kg )
I = Q.GetGeneralizedMomentum()
