% a known command on the wrong kind of object says which objects take it (language.md, Diagnostics)
NewtonianFrame N
RigidBody B
RigidFrame C
Particle Q
Variable q'
B.RotateZ(N, q)
v> = B.GetVelocity(N)
u> = C.GetAcceleration(N)
Q.RotateZ(N, q)
