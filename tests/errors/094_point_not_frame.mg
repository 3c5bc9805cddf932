NewtonianFrame N
Point Tip
RigidFrame R
R.RotateZ(Tip, 1)
