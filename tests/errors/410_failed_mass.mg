NewtonianFrame N
Particle Q
Variable x''
Constant g = 9.81 m/s^2
Q.SetMass( mQ = 2 lb )
Q.Translate( No, x*Nx> )
vB> = Q.GetVelocity( B )
w = Dot( vB>, Nx> )
KE = Q.GetKineticEnergy()
Q.AddForceGravity( -g*Ny> )
Zero = Dot( Q.GetDynamics(), Nx> )
Q.Frobnicate( 1 )
