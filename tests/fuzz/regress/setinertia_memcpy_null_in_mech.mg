NewtonianFrame N
RigidBody B
B.SetInertia(Bmc, 1, 2)
