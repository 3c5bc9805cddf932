% Problem 12.3: angular momentum of a particle Q (1 kg) about No, in the plane of Nx> and Ny>.
NewtonianFrame N
RigidFrame     A                              % turns with the line from No to Q (left figure)
Particle       Q, P                           % Q on the circle, P on the line
Q.SetMass( m = 1 kg )
P.SetMass( m )
Constant       R = 4 m, speed = 12 m/s        % the radius (and the line's distance), the speed
Variable       qA', s'
qA' = speed/R                                 % 12 m/s on a circle of radius 4 m: 3 rad/s
s' = speed                                    % 12 m/s toward +Nx> on the line y = 4 m
A.RotateNegativeZ( N, qA )                    % clockwise, seen from +Nz>
Q.Translate( No, R*Ay> )
P.Translate( No, s*Nx> + R*Ny> )
HQ> = Q.GetAngularMomentum( No )
HP> = P.GetAngularMomentum( No )
HQz = EvaluateToNumber( Dot( HQ>, Nz> ) )
HPz = EvaluateToNumber( Dot( HP>, Nz> ) )
