% Corpus 3: a bead Q in a smooth straight tube B that spins at a constant rate w about the
% vertical Nz> (F = m a with the contact forces as algebraic unknowns).
NewtonianFrame N
RigidFrame     B
Particle       Q
Constant       w = 2 rad/s, g = 9.81 m/s^2
Q.SetMass( m = 0.1 kg )
Variable       r'', Fn1, Fn2
B.RotateZ( N, w*t )
Bo.Translate( No, 0> )
Q.Translate( Bo, r*Bx> )
Q.AddForceGravity( -g*Nz> )
Q.AddForce( Fn1*By> + Fn2*Bz> )
Eq[1] = Dot( Q.GetDynamics(), Bx> )
Eq[2] = Dot( Q.GetDynamics(), By> )
Eq[3] = Dot( Q.GetDynamics(), Bz> )
Solve( Eq, r'', Fn1, Fn2 )
vB> = Q.GetVelocity( B )
aB> = Q.GetAcceleration( B )
vBx = Dot( vB>, Bx> )
aBx = Dot( aB>, Bx> )
aBy = Dot( aB>, By> )
Constant       r0 = 0.1 m, v0 = 0.05 m/s
Rc = r0*cosh(w*t) + v0/w*sinh(w*t)
Vc = r0*w*sinh(w*t) + v0*cosh(w*t)
ErrR = r - Rc
ErrV = vBx - Vc
ErrA = aBx - w^2*Rc
ErrFn1 = Fn1 - 2*m*w*Vc
ErrFn2 = Fn2 - m*g
Input  r = 0.1 m, r' = 0.05 m/s
Input  tFinal = 2 s, tStep = 0.02 s, absError = 1.0E-12, relError = 1.0E-12
Output t s, r m, ErrR m, ErrV m/s, ErrA m/s^2, aBy m/s^2, ErrFn1 N, ErrFn2 N
ODE()  bead_tube
