NewtonianFrame N
RigidFrame     E                                  % Ex> points from O toward Q
Point          O( N )                             % Earth's centre, fixed in N
Particle       Q                                  % satellite
Constant       G = 6.67E-11 N*m^2/kg^2, mE = 5.97E24 kg
Q.SetMass( m = 200 kg )
Variable       r'', theta''
E.RotateZ( N, theta )
Q.Translate( O, r*Ex> )
U = -G*mE*m/r                                     % gravitational potential energy of Q
Lag = System.GetDynamicsLagrange( SystemPotential = U )
Solve( Lag, r'', theta'' )
x = r*cos(theta);  y = r*sin(theta)
HConstant = Dot( Q.GetAngularMomentum(O), Nz> )
KePe = System.GetKineticEnergy() + U
Input theta = 0 degrees, theta' = 0.3 rad/hour, r = 42108 km, r' = 0 km/hour
Input tFinal = 48 hours, tStep = 0.2 hours, absError = 1.0E-7
OutputPlot x km, y km
Output t hours, theta degrees, r km, x km, y km, HConstant kg*m^2/sec, KePe Joules
ODE() orbit_lagrange
