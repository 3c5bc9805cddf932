% Rolling disk on a horizontal plane, in the style of a problem set: heading A, lean B, disk D.
% Change of variables to the measures wx, wy, wz of w_D_N> along the lean frame B (shorter
% equations), rolling without slip by SolveDt, Kane's method. Energy is conserved.
NewtonianFrame N
RigidFrame A, B
RigidBody D
Constant r = 0.5 m, g = 9.8 m/s^2
Variable qA', qB', qD', x'', y'', wx', wy', wz'
D.SetMassInertia( m = 2 kg, Dcm, B, J = m*r^2/4, 2*J, J )   % symmetric about Dy> = By>
A.RotateZ( N, qA )
B.RotateX( A, qB )
D.RotateY( B, qD )
% kinematical differential equations from w_D_N> = wx*Bx> + wy*By> + wz*Bz>
Wq> = qA'*Az> + qB'*Bx> + qD'*By>
Kin[1] = Dot( Wq>, Bx> ) - wx
Kin[2] = Dot( Wq>, By> ) - wy
Kin[3] = Dot( Wq>, Bz> ) - wz
Solve( Kin, qA', qB', qD' )
D.SetAngularVelocity( N, wx*Bx> + wy*By> + wz*Bz> )
Dcm.Translate( No, x*Nx> + y*Ny> + r*Bz> )
% the contact point has no velocity: v_Dcm_N> = Cross( w_D_N>, r*Bz> )
Roll> = Dcm.GetVelocity(N) - Cross( D.GetAngularVelocity(N), r*Bz> )
Roll[1] = Dot( Roll>, Nx> )
Roll[2] = Dot( Roll>, Ny> )
SolveDt( Roll, x', y' )
v_Dcm_N> := Cross( D.GetAngularVelocity(N), r*Bz> )    % the same velocity, in B: shorter equations
System.AddForceGravity( -g*Nz> )
SetGeneralizedSpeed( wx, wy, wz )
Dynamics = System.GetDynamicsKane()
Energy = System.GetKineticEnergy() + m*g*r*Dot( Bz>, Nz> )
Input qA = 0 deg, qB = 10 deg, qD = 0 deg, x = 0 m, y = 0 m
Input wx = 0.2 rad/s, wy = 6 rad/s, wz = 0.5 rad/s, tFinal = 4 s, tStep = 0.5 s
Output t s, qB deg, Energy J
ODE( Dynamics, wx', wy', wz' ) rolling_disk_wxyz
