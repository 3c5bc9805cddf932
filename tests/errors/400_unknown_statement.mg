NewtonianFrame N
Variable phi''
Inptu phi = 30 deg
RigidFrme R
Foo bar
R.RotateZ( N, phi )
RigidFrme S, T2( R )
S.RotateX( R, phi )
Q = T2
w = zz + phi + bar
