NewtonianFrame N
Constant k = 100 N/mmm
Constant g = 9.81 m/ss, L = 2*zz
Particle Q
Point P( B )
Variable x'' = -k*x + qq
y = k + g + L
P.Translate( No, x*Nx> )
Q.SetMass( m = 2 kg )
Q.Translate( P, 0> )
Specified F = sin(ww*t)
z = F + x
