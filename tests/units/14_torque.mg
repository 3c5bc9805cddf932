NewtonianFrame N
RigidBody B
Constant F = 2 N
B.AddTorque( F*Nz> )
