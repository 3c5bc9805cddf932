NewtonianFrame N
RigidBody D
Point Do
