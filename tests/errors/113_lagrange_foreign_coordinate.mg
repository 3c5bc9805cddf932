NewtonianFrame N
Particle Q
Constant m = 1 kg
Variable x'', z''
Q.SetMass(m)
Q.Translate(No, x*Nx> + z*Nz>)
SetGeneralizedCoordinates(x)
Lag = System.GetDynamicsLagrange()
