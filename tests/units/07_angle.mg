NewtonianFrame N
RigidFrame R
Constant Len = 0.8 m
Variable phi''
R.RotateZ( N, Len*phi )
Input phi = 30 deg
