% Double pendulum: derivation only (no ODE), in the style of a homework problem. Kane's and
% Lagrange's equations, their difference (zero), the transcript saved as .all and .html.
NewtonianFrame N
RigidFrame A, B
Particle P, Q
Constant La = 1 m, Lb = 0.5 m, g = 9.81 m/s^2
Variable qA'', qB''
P.SetMass( mP = 1 kg )
Q.SetMass( mQ = 0.5 kg )
A.RotateZ( N, qA )
B.RotateZ( A, qB )
P.Translate( No, La*Ax> )
Q.Translate( P, Lb*Bx> )
System.AddForceGravity( g*Nx> )
Kane = System.GetDynamicsKane()
Lagrange = System.GetDynamicsLagrange()
Zero = Expand( Kane - Lagrange )
KE = System.GetKineticEnergy()
Save double_pendulum_derive.all
Save double_pendulum_derive.html
