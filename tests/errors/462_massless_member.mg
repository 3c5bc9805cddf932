% language.md 7.1, 7.8: a frame without mass is a member of System( ... ) for GetDynamics,
% GetStatics and the resultants, and refused, with its reason, by the getters that need mass
NewtonianFrame N
RigidFrame A
RigidBody  B
Variable   q''
A.RotateZ( N, q )
B.RotateZ( A, q )
Bcm.Translate( No, 0> )
D> = System( A, B ).GetStatics( No )
K = System( A, B ).GetKineticEnergy()
p> = System( B, A ).GetTranslationalMomentum()
S> = System( N, B ).GetDynamics()
