% language.md 7.8: GetGeneralizedMomentum, GetEnergyCheckKane, GetInertiaMatrix and
% GetMomentOfInertia are LATER, reported before their receiver and arguments are read
NewtonianFrame N
RigidBody B
p = System.GetGeneralizedMomentum()
c = System.GetEnergyCheckKane()
I = B.GetInertiaMatrix(Bcm, N)
J = Undeclared.GetMomentOfInertia(Bcm, Nx>)
