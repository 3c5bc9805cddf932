% Corpus 2: a simple pendulum by Lagrange's method, written in feet and pounds-mass. Its half
% period is compared with the exact one, T/2 = pi*sqrt(Len/g)/AGM(1, cos(phi0/2)).
NewtonianFrame N
RigidFrame     R
Particle       Bob
Constant       Len = 2.5 ft, g = 32.174 ft/s^2
Bob.SetMass( mB = 3 lbm )
Variable       phi''
R.RotateZ( N, phi )
Bob.Translate( No, -Len*Ry> )
U = -mB*g*Len*cos(phi)
Lag = System.GetDynamicsLagrange( SystemPotential = U )
Solve( Lag, phi'' )
KE = System.GetKineticEnergy()
Constant       E0
Drift = KE + U - E0
Input  phi = 60 deg, phi' = 0 rad/s
Input  E0 = EvaluateToNumber( KE + U )
Input  tFinal = 2.5 s, tStep = 0.001 s, absError = 1.0E-12, relError = 1.0E-12
Output t s, phi deg, phi' rad/s, KE ft*lbf, Drift ft*lbf
ODE()  pendulum_ft_lbm
