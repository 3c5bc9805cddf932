% tests/scripts/setdt_pendulum.mg - an auxiliary speed prescribed by SetDt (language.md 6.1), run by
% tests/e2e/setdt.sh: a particle on a rod of length L swings about No; ur, the speed of Q along the
% rod away from No, is a generalized speed that SetDt( ur = 0 ) prescribes, so Kane's equations
% keep its row, which gives the rod's tension Tn = m*(g*cos(q) + L*q'^2).
NewtonianFrame N
RigidFrame     B
Particle       Q
Constant       L = 1 m, g = 9.81 m/s^2
Q.SetMass( m = 2 kg )
Variable       q'', ur'
Variable       Tn                            % the rod's tension
B.RotateZ( N, q )
Q.SetPosition( No, -L*By> )
Q.SetVelocity( N, L*q'*Bx> - ur*By> )        % ur: along the rod, away from No
Q.AddForceGravity( -g*Ny> )
Q.AddForce( No, Tn*By> )                     % the rod pulls Q toward No
SetGeneralizedSpeed( q', ur )
SetDt( ur = 0 )
Kane = System.GetDynamicsKane()
Solve( Kane, q'', Tn )
Check = Tn - m*(g*cos(q) + L*q'^2)
Input  q = 60 deg, q' = 1 rad/s
Input  tFinal = 4 s, tStep = 0.1 s, absError = 1.0E-12, relError = 1.0E-12
Output t s, q deg, q' rad/s, Tn N, Check N
ODE()  setdt_pendulum
