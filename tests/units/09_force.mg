NewtonianFrame N
Particle Q
Q.SetMass( m = 2 kg )
Constant g = 9.8 m/s^2
Q.AddForce( g*Nx> )
