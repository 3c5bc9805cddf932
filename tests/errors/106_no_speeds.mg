NewtonianFrame N
Particle Q
Q.SetMass(m = 1)
K = System.GetDynamicsKane()
