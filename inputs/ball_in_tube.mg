% A ball B rolling without slip on the inside wall of a vertical tube T that spins freely about
% its axis Nz> (a frictionless bearing at No).  The carrier frame C turns with the ball about Nz>,
% so that Cy> points from the axis to the ball's centre.  B is oriented by Euler parameters
% (language.md 3.2), which have no singular orientation, so the ball may spin fast about any axis.
% A spinning ball in a vertical tube does not just fall: it sinks and rises again along the wall,
% while it goes round at theta' = (Ra*phi' - Rb*wz)/(Ra - Rb) (the rolling constraint).
NewtonianFrame N
RigidBody      T                              % the tube, radius Ra
RigidBody      B                              % the ball, radius Rb
RigidFrame     C                              % the carrier frame
Point          Ba( B )                        % the point of the ball that touches the tube
Constant       Ra = 0.05 m, Rb = 0.01 m, g = 9.81 m/s^2
Variable       phi'', theta', z', wx', wy', wz', e0', e1', e2', e3'
T.SetMassInertia( mT = 0.05 kg, mT*Ra^2/2, mT*Ra^2/2, mT*Ra^2 )
B.SetMass( mB = 0.033 kg )
B.SetInertia( Bcm, 2/5*mB*Rb^2*1>> )          % a solid sphere: the same about every axis
%
% ---- rotations: the tube by phi, the carrier by theta, the ball by its angular velocity ----
T.RotateZ( N, phi )
C.RotateZ( N, theta )
B.SetAngularVelocity( N, wx*Cx> + wy*Cy> + wz*Cz> )           % measures along the carrier's axes
B.SetRotationMatrixODE( N, EulerParameters, e0, e1, e2, e3 )  % B_N, and e0' ... e3' from w_B_N>
%
% ---- positions ----
To.Translate( No, 0> )
Tcm.Translate( To, 0> )
Bcm.Translate( No, (Ra - Rb)*Cy> + z*Cz> )
Bo.Translate( Bcm, 0> )
% Ba and Bcm are both points of B (welded to B by their declarations), so this is the ball's
% material point at the wall: v_Ba_N> = v_Bcm_N> + Cross(w_B_N>, Rb*Cy>) (language.md 4.2).
Ba.Translate( Bcm, Rb*Cy> )
%
% ---- rolling without slip: Ba has no velocity in the tube along the wall ----
Roll[1] = Dot( Ba.GetVelocity(T), Cx> )
Roll[2] = Dot( Ba.GetVelocity(T), Cz> )
SolveDt( Roll, theta', z' )
%
% ---- equations of motion (Kane), gravity along -Nz> ----
SetGeneralizedSpeed( phi', wx, wy, wz )
System.AddForceGravity( -g*Nz> )
Kane = System.GetDynamicsKane()
%
% ---- checks: the energy, and the slip written out (the ball's point minus the tube's point) ----
Energy = System.GetKineticEnergy() + System.GetForceGravityPotentialEnergy( -g*Nz>, No )
Constant       Energy0                        % the energy at t = 0 (its Input below)
Drift = Energy/Energy0 - 1                    % the relative change of the energy: 0 in theory
Slip> = Bcm.GetVelocity(N) + Cross( B.GetAngularVelocity(N), Rb*Cy> ) - Cross( T.GetAngularVelocity(N), Bcm.GetPosition(No) + Rb*Cy> )
SlipX = Dot( Slip>, Cx> );  SlipY = Dot( Slip>, Cy> );  SlipZ = Dot( Slip>, Cz> )
%
Input  phi = 0 deg, theta = 0 deg, z = 0 m, phi' = 10 rad/s
Input  e0 = 1, e1 = 0, e2 = 0, e3 = 0         % B starts aligned with N
Input  wx = 0 rad/s, wy = 0 rad/s, wz = 125 rad/s
Input  Energy0 = EvaluateToNumber( Energy )
Input  tFinal = 15 s, tStep = 0.01 s, absError = 1.0E-12, relError = 1.0E-12
Output t s, z m, theta deg, phi' rad/s, wx rad/s, wy rad/s, wz rad/s, Energy J, Drift, SlipX m/s, SlipY m/s, SlipZ m/s
Animate( N, No, T, B )                        % ball_in_tube.2 (T) and ball_in_tube.3 (B), for MGView
ODE( Kane, phi'', wx', wy', wz' )  ball_in_tube
