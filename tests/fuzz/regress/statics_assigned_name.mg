% GetStaticsKane with an assigned name in a force: mech/kane.c's kane_at_rest freed its list of
% names, which lives in the arena (free(): invalid pointer, found with a course sample)
NewtonianFrame N
RigidBody      A
Variable       q''
Constant       L = 1 m, g = 9.81 m/s^2, k = 10 N*m
Variable       Tq
A.SetMass( m = 1 kg )
A.RotateZ( N, q )
Acm.Translate( No, L*Ax> )
Spring = k*q
A.AddTorque( N, (Tq - Spring)*Nz> )
System.AddForceGravity( -g*Ny> )
Zero = System.GetStaticsKane()
Solve( Zero, Tq )
