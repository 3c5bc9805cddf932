NewtonianFrame N
RigidBody B
B.SetInertia(Bcm, 1, 2)
