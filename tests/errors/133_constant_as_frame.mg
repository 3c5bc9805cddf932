% language.md 0.2: the frame argument of a command is an object; only the constant b has this name
NewtonianFrame N
RigidFrame C
Constant b = 0 N*m*s/rad
Variable q
C.RotateZ( B, q )
