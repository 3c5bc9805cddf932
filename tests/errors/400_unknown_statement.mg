NewtonianFrame N
Variable phi''
Inptu phi = 30 deg
RigidFrme R
Foo bar
