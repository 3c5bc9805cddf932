NewtonianFrame N
Particle Q
Q.SetMass( m = 2 kg )
Variable x''
Q.Translate( No, x*Nx> )
Constant k = 3 N/m
Lag = System.GetDynamicsLagrange( k*x )
Input x = 1 m
