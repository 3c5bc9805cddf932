% Two-wheeled robot (differential drive): chassis B with heading qA, wheels WL and WR on an
% axle along By>, rolling without slip; forward speed v and turn rate wA as generalized speeds.
% Equal motor torques Tm on both wheels from a standstill in a straight line: the robot goes
% straight with v = 2*Tm/r/(mB + 2*mW + 2*Jw/r^2)*t.
NewtonianFrame N
RigidBody B, WL, WR
Constant r = 0.1 m, d = 0.2 m, Tm = 0.3 N*m, g = 9.8 m/s^2
Variable x', y', qA', qL', qR', v', wA'
B.SetMassInertia( mB = 4 kg, 0.05 kg*m^2, 0.04 kg*m^2, IBz = 0.08 kg*m^2 )
WL.SetMassInertia( mW = 0.5 kg, Jt = mW*r^2/4, Jw = mW*r^2/2, Jt )
WR.SetMassInertia( mW, Jt, Jw, Jt )
B.RotateZ( N, qA )
WL.RotateY( B, qL )
WR.RotateY( B, qR )
qA' = wA
Bcm.Translate( No, x*Nx> + y*Ny> + r*Nz> )
WLcm.Translate( Bcm, d*By> )
WRcm.Translate( Bcm, -d*By> )
% rolling without slip: forward speed v along Bx>, no side slip, wheel rates from v and wA
x' = v*cos(qA)
y' = v*sin(qA)
qL' = (v - d*wA)/r
qR' = (v + d*wA)/r
Slip = Dot( WLcm.GetVelocity(N), Bx> ) - r*qL' + Dot( WRcm.GetVelocity(N), Bx> ) - r*qR'   % 0: they roll
WL.AddTorque( B, Tm*By> )
WR.AddTorque( B, Tm*By> )
System.AddForceGravity( -g*Nz> )
SetGeneralizedSpeed( v, wA )
Dynamics = System.GetDynamicsKane()
FactorQuadratic( Dynamics, v, wA )
Accel = 2*Tm/r/(mB + 2*mW + 2*Jw/r^2)
Input x = 0 m, y = 0 m, qA = 0 deg, qL = 0 deg, qR = 0 deg, v = 0 m/s, wA = 0 rad/s
Input tInitial = 0 s, tFinal = 2 s, tStep = 0.5 s
Output t s, v m/s, Accel m/s^2, y m, qA deg, Slip m/s
ODE( Dynamics, v', wA' ) two_wheeled_robot
