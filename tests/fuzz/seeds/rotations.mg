% seed (issue 16): the rotation statements and getters of language.md 3.2, plural declarations
Newtonian N
RigidFrames A, B, C
RigidBodies D, E
Points P(A), Q
Particles R1, R2
Variables q1'', q2'', q3''
Constants L = 1 m, g = 9.81 m/s^2
A.RotatePositiveX(N, q1)
B.RotateNegativeX(A, q2)
C.Rotate(B, BodyXYZ, q1, q2, q3)
D.SetRotationMatrixX(N, q1)
D.SetAngularVelocityAcceleration(N, q1'*Dx>)
E.SetRotationMatrix(N, SpaceZYX, q1, q2, q3)
E.SetAngularVelocity(N, q1'*Ex> + q2'*Ey>)
E.SetAngularAcceleration(N, q1''*Ex> + q2''*Ey>)
wC> = C.GetAngularVelocity(N)
aC> = C.GetAngularAcceleration(N)
c11 = Dot(Cx>, Nx>)
sC = C.GetAngularSpeed(N)
D.SetMassInertia(mD = 2 kg, 1, 2, 3)
E.SetMass(mE = 1 kg)
E.SetInertia(Ecm, 1, 2, 3, 0.1, 0, 0)
R1.SetMass(m1 = 1 kg); R2.SetMass(m2 = 1 kg)
Ao.Translate(No, 0>)
Dcm.Translate(No, L*Dx>)
Ecm.Translate(Dcm, L*Ex>)
R1.Translate(Ecm, L*Ey>)
R2.Translate(R1, L*Cz>)
P.Translate(Ao, L*Ay>)
Q.Translate(No, L*Ny>)
System.AddForceGravity(-g*Ny>)
Zero> = System.GetDynamics(No)
KE = System.GetKineticEnergy()
Input tFinal = 1 s, q1 = 0.1 rad, q2 = 0.2 rad, q3 = 0.3 rad
Animate(N, No, B, Q)
RC = C.GetRotationMatrix(N)
