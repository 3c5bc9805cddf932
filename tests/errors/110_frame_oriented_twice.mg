NewtonianFrame N
RigidFrame A
Variable q
A.RotateZ(N, q)
A.RotateX(N, q)
