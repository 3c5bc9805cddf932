% Corpus 8: a disk D fixed on a shaft S at a tilt alpha; the shaft turns about Nz> in its
% bearings, driven by a motor torque Km*(W - q'). The spin follows
% q' = W + (q0' - W)*exp(-Km*t/J) with J = Ia*cos(alpha)^2 + It*sin(alpha)^2, and the bearing
% moment the tilted disk needs is q'^2*(Ia - It)*sin(alpha)*cos(alpha) about the axis
% Sx> (with -q''*(Ia - It)*sin(alpha)*cos(alpha) about Sy>).
NewtonianFrame N
RigidFrame     S
RigidBody      D
Constant       alpha = 10 deg, W = 20 rad/s, Km = 0.05 N*m*s/rad
D.SetMassInertia( m = 1.2 kg, It = 0.003 kg*m^2, It, Ia = 0.006 kg*m^2 )
Variable       q''
S.RotateZ( N, q )
D.RotateX( S, alpha )
So.Translate( No, 0> )
Do.Translate( So, 0> )
Dcm.Translate( Do, 0> )
S.AddTorque( Km*(W - q')*Sz> )
Kane = System.GetDynamicsKane()
Solve( Kane, q'' )
M> = D.GetDynamics( Dcm )
Mx = Dot( M>, Sx> )
My = Dot( M>, Sy> )
J = Ia*cos(alpha)^2 + It*sin(alpha)^2
Constant       w0 = 5 rad/s
ErrW = q' - (W + (w0 - W)*exp(-Km*t/J))
ErrMx = Mx - q'^2*(Ia - It)*sin(alpha)*cos(alpha)
ErrMy = My + q''*(Ia - It)*sin(alpha)*cos(alpha)
Input  q = 0 deg, q' = 5 rad/s
Input  tFinal = 2 s, tStep = 0.02 s, absError = 1.0E-12, relError = 1.0E-12
Output t s, q' rad/s, Mx N*m, ErrW rad/s, ErrMx N*m, ErrMy N*m
ODE()  tilted_disk
