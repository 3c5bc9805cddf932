% Roof Q of a building whose base B is shaken horizontally by an earthquake
NewtonianFrame N
Point      B()             z                       % base, moves with the ground
Particle   Q                                      % roof
Q.SetMass( m = 5000 kg )
Constant   beq = 1000 N*s/m, keq = 20000 N/m      % columns: damping, stiffness
Constant   A = 0.1 m, ratio = 0.8 noUnits         % ground amplitude, Omega/wn
Constant   wn = sqrt(keq/m), Omega = ratio*wn     % symbolic constants
Variable   x''                                    % roof displacement relative to the base
B.Translate( No, A*sin(Omega*t)*Nx> )
Q.Translate( B, x*Nx> )
A.AddForceDamper( B, beq )                        % non-conservative: a generalized force
U = 0.5*keq*x^2                                   % elastic energy of the columns
Lag = System.GetDynamicsLagrange( SystemPotential = U )
Solve( Lag, x'' )
Input  x = 0 m, x' = 0 m/s
Input  tFinal = 150 sec, tStep = 0.01 sec
Output t sec, x m, x'' m/s^2
ODE()  quake_lagrange
