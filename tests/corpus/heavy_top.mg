% Corpus 5: a heavy symmetric top spinning about its fixed tip No, oriented by BodyZXZ angles
% (precession psi, nutation theta, spin phi), by Kane's method with the speeds q'.
% Its energy and the two momenta about Nz> and about the symmetry axis Bz> are conserved.
NewtonianFrame N
RigidBody      B
Constant       g = 9.81 m/s^2, h = 0.04 m
B.SetMassInertia( m = 0.3 kg, It = 2.0E-4 kg*m^2, It, Ia = 1.2E-4 kg*m^2 )
Variable       psi'', theta'', phi''
B.Rotate( N, BodyZXZ, psi, theta, phi )
Bo.Translate( No, 0> )
Bcm.Translate( Bo, h*Bz> )
System.AddForceGravity( -g*Nz> )
Kane = System.GetDynamicsKane()
Solve( Kane, psi'', theta'', phi'' )
KE = System.GetKineticEnergy()
PE = System.GetForceGravityPotentialEnergy( -g*Nz>, No )
Hz = Dot( B.GetAngularMomentum(No), Nz> )
Ha = Dot( B.GetAngularMomentum(No), Bz> )
Constant       E0, Hz0, Ha0
Drift = KE + PE - E0
DHz = Hz - Hz0
DHa = Ha - Ha0
Input  psi = 0 deg, theta = 20 deg, phi = 0 deg, psi' = 1 rad/s, theta' = 0 rad/s, phi' = 150 rad/s
Input  E0 = EvaluateToNumber( KE + PE ), Hz0 = EvaluateToNumber( Hz ), Ha0 = EvaluateToNumber( Ha )
Input  tFinal = 2 s, tStep = 0.01 s, absError = 1.0E-12, relError = 1.0E-12
Output t s, psi deg, theta deg, KE J, Drift J, DHz kg*m^2/s, DHa kg*m^2/s
ODE()  heavy_top
