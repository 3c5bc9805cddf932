% language.md 7.2: the generalized forces and statics by Kane's and Lagrange's methods are
% commands of System alone, and need generalized speeds
NewtonianFrame N
RigidBody B
Particle  Q
Fr = System.GetGeneralizedForce()
Z = System( B ).GetStaticsKane()
F = B.GetGeneralizedEffectiveForce()
L = Q.GetStaticsLagrange()
