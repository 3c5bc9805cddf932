% inputs/linkage_statics.mg - statics by Kane's method (language.md 7.2): a two-link arm in a
% vertical plane, held still by two motor torques. Link A turns about the shoulder No (qA from
% the horizontal Nx>), link B about the elbow Bo (qB relative to A); a payload P hangs at B's
% tip. System.GetStaticsKane() gives the equilibrium equations (every speed and rate zero),
% Solve gives the holding torques TA (on A from N) and TB (on B from A) at every pose, and
% EvaluateAtInput their values at one.
NewtonianFrame N
RigidBody      A, B
Particle       P
Constant       LA = 0.6 m, LB = 0.45 m, g = 9.81 m/s^2
Variable       qA'', qB''                    % the pose; qA' and qB' are the generalized speeds
Variable       TA, TB                        % the unknown holding torques
A.SetMassInertia( mA = 2 kg, 0, mA*LA^2/12, mA*LA^2/12 )
B.SetMassInertia( mB = 1.5 kg, 0, mB*LB^2/12, mB*LB^2/12 )
P.SetMass( mP = 0.8 kg )
A.RotateZ( N, qA )
B.RotateZ( A, qB )
Acm.Translate( No, LA/2*Ax> )                % uniform links: mass centres at mid-length
Bo.Translate( No, LA*Ax> )                   % the elbow
Bcm.Translate( Bo, LB/2*Bx> )
P.Translate( Bo, LB*Bx> )                    % the payload at the tip
System.AddForceGravity( -g*Ny> )
A.AddTorque( N, TA*Nz> )                     % shoulder motor: on A, and -TA*Nz> on N
B.AddTorque( A, TB*Nz> )                     % elbow motor: on B, and -TB*Nz> on A
Zero = System.GetStaticsKane()               % -Fr at rest: one equation per speed
Solve( Zero, TA, TB )                        % TA, TB in terms of the pose
% the torques that hold the arm at one pose
TAnum = EvaluateAtInput( TA, qA = 30 deg, qB = -45 deg )   % -> TAnum = 23.43083 (N*m)
TBnum = EvaluateAtInput( TB, qA = 30 deg, qB = -45 deg )   % -> TBnum = 6.609323 (N*m)
