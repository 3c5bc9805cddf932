% language.md 3.2: rotations about an axis and by Euler parameters, misused
NewtonianFrame N
RigidFrame A, B, C, D, E, F
Variable q', x', e0', e1', e2', e3'
A.Rotate( N, x*Nx> + Ny>, q )
B.SetRotationMatrix( N, 0>, q )
C.Rotate( N, EulerParameters, e0, e1, e2, e3 )
D.SetRotationMatrix( N, Quaternion, e0, e1, e2 )
E.Rotate( N, Nz>, q, x )
F.SetEulerParameterODE( N, e0, e1, e2, e3 )
