% Corpus 7: two pucks on a smooth table joined by a spring and a damper, one of them pushed by
% a constant force. GetPower counts the spring and damper pair (language.md 7.8).
NewtonianFrame N
Particle       P1, P2
Variable       x1'', y1'', x2'', y2''
Constant       k = 40 N/m, c = 0.8 N*s/m, Ln = 0.5 m, F0 = 3 N
P1.SetMass( m1 = 1 kg )
P2.SetMass( m2 = 2 kg )
P1.Translate( No, x1*Nx> + y1*Ny> )
P2.Translate( No, x2*Nx> + y2*Ny> )
P2.AddForceSpring( P1, k, Ln )
P2.AddForceDamper( P1, c )
P1.AddForce( F0*Nx> )
Dyn[1] = Dot( P1.GetDynamics(), Nx> )
Dyn[2] = Dot( P1.GetDynamics(), Ny> )
Dyn[3] = Dot( P2.GetDynamics(), Nx> )
Dyn[4] = Dot( P2.GetDynamics(), Ny> )
Solve( Dyn, x1'', y1'', x2'', y2'' )
KE = System.GetKineticEnergy()
Power = System.GetPower()
PowErr = Power - Dt(KE)
Constant       X0, VX0, Y0, VY0
Xcm = (m1*x1 + m2*x2)/(m1 + m2)
Ycm = (m1*y1 + m2*y2)/(m1 + m2)
ErrXcm = Xcm - (X0 + VX0*t + F0/(2*(m1 + m2))*t^2)
ErrYcm = Ycm - (Y0 + VY0*t)
Input  x1 = 0 m, y1 = 0 m, x2 = 0.8 m, y2 = 0.3 m
Input  x1' = 0 m/s, y1' = 0.5 m/s, x2' = -0.2 m/s, y2' = 0 m/s
Input  X0 = EvaluateToNumber( Xcm ), Y0 = EvaluateToNumber( Ycm )
Input  VX0 = EvaluateToNumber( Dt(Xcm) ), VY0 = EvaluateToNumber( Dt(Ycm) )
Input  tFinal = 5 s, tStep = 0.05 s, absError = 1.0E-12, relError = 1.0E-12
Output t s, Power W, PowErr W, ErrXcm m, ErrYcm m
ODE()  two_pucks
