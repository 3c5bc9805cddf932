% A tour of the CORE statements that the other real-style scripts do not use: a crane-like arm
% (base A turned about Nz>, boom B pitched, a fixed bracket F, a hook H on a spring), written
% the way a problem set would. Derivation only.
Newtonian N
RigidFrame A, B, F(B), K
RigidBody H
PoPartialsint E(B), Tip(B)
Constant Lb = 2 m, k = 50 N/m, Ln = 0.5 m, g = 9.81 m/s^2, b = 0.3 N*s/m
Variable qA'', qB'', z'', ux', uy'
Specified Tq
SetGeneralizedSpeed( qA', qB', z' )
A.RotatePositiveZ( N, qA )
B.RotateNegativeY( A, qB )
F.SetRotationMatrixX( B, pi/6 )
K.SetRotationMatrix( N, SpaceZYX, 0.1, 0.2, 0.3 )
H.RotateZ( N, qA )
H.SetAngularVelocityAcceleration( N, qA'*Nz> )
H.SetMassInertia( mH = 20 kg, IH = 0.4 kg*m^2, IH, IH )
E.Translate( No, Lb*Bx> )
Tip.SetPosition( E, Ln*Bx> )
Tip.SetVelocity( N, E )
Tip.SetAcceleration( N, E )
Hcm.Translate( E, -z*Nz> )
Ho.SetPosition( Hcm, 0> )
Hcm.AddForceSpring( E, k, Ln )
Hcm.AddForceDamper( E, b )
System.AddForceGravity( -g*Nz> )
B.AddTorque( A, Tq*By> )
Up> = GetUnitVector( E.GetPosition(No) )Ho
Reach2 = E.GetDistanceSquared( No )
Partials = Hcm.GetPartialVelocity( N )
Vz> = Hcm.GetPartialVelocity( N, z' )
WPart> = B.GetPartialAngularVelocity( N, qB' )
Fnet> = H.GetResultantForce()
Mnet> = H.GetResultantMoment( E )
Cm> = System( H ).GetCmPosition( No )
Power = System.GetPower()
Reach = E.GetDistance( No )
Angle = GetAngleBetweenVectors( Bx>, Nz> )
Angle1 = GetAngleBetweenUnitVectors( Bx>, Nz> )
Tilt = asinDegrees( Dot( Up>, Nz> ) ) + sinDegrees( 30 ) + sinh( 0 ) + floor( 2.5 )
Mass = EvaluateAtInput( mH*g )
Misc = exp(0) + abs(-1) + atan2(0, 1) + min(1, 2) + max(1, 2) + log(1) + log10(1) + sqrt(4) + Squared(2) + sign(-3) + ceil(0.5) + round(0.4) + int(1.7) + cosh(0) + tanh(0) + asin(0) + acos(1) + atan(0) + tan(0) + cos(0) + sin(0) + cosDegrees(0) + tanDegrees(0) + acosDegrees(1) + atanDegrees(0) + atan2Degrees(0, 1)
Dependent[1] = ux - uy
Constrain( Dependent[uy] )
Rate> = Dt( Up>, N )
Echo( Fnet>, F_B, Partials )
Save core_tour.all
