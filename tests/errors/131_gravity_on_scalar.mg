% a scalar receiver of AddForceGravity is refused (mgc crashed here before)
NewtonianFrame N
Constant k = 2
k.AddForceGravity(-9.8*Ny>)
