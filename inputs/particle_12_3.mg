% Problem 12.3: angular momentum of a particle Q (1 kg) about No, in the plane of Nx> and Ny>.
NewtonianFrame N
RigidFrame     A                              % turns with the line from No to Q (left figure)
Particle       Q, P                           % Q on the circle, P on the line
Q.SetMass( m = 1 kg )
P.SetMass( m )
Variable       qA', s'
qA' = 3                                       % 12 m/s on a circle of radius 4 m: 3 rad/s
s' = 12                                       % 12 m/s toward +Nx> on the line y = 4 m
A.RotateNegativeZ( N, qA )                    % clockwise, seen from +Nz>
Q.Translate( No, 4*Ay> )
P.Translate( No, s*Nx> + 4*Ny> )
HQ> = Q.GetAngularMomentum( No )
HP> = P.GetAngularMomentum( No )
HQz = EvaluateToNumber( Dot( HQ>, Nz> ) )
HPz = EvaluateToNumber( Dot( HP>, Nz> ) )
