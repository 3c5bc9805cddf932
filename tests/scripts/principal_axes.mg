% tests/scripts/principal_axes.mg - GetEigen of inertia dyadics (language.md 0.9; tests/e2e/matrix_eigen.sh):
% the principal moments and axes of a body whose inertia is given in its own basis with a product of
% inertia (closed form: 2, 4 and 5 kg*m^2, axes (Bx> -+ By>)/sqrt(2) and Bz>), and of a dyadic with
% principal moments 1, 2, 4 along the axes of a frame C turned by three angles from B, expressed in B.
NewtonianFrame N
RigidBody B
RigidFrame C
Constant mB = 10 kg
B.SetMass( mB )
B.SetInertia( Bcm, 3 kg*m^2, 3 kg*m^2, 5 kg*m^2, 1 kg*m^2, 0 kg*m^2, 0 kg*m^2 )
Moments = GetEigen( I_B_Bcm>>, Axes )
Orth = GetTranspose(Axes)*Axes - GetIdentityMatrix(3)
ErrMoments = Moments - [2; 4; 5]
C.SetRotationMatrix( B, BodyXYZ, 0.3, -0.5, 0.7 )
J>> = 1*Cx>*Cx> + 2*Cy>*Cy> + 4*Cz>*Cz>
JB>> = Express( J>>, B )
Pm = GetEigen( JB>>, U )
ErrPm = Pm - [1; 2; 4]
% U's columns are Cx>, Cy>, Cz> in B's basis, up to their signs: U^T * B_C is diagonal, each +-1
G = EvaluateToNumber( GetTranspose(U)*B_C )
OrthU = GetTranspose(U)*U - GetIdentityMatrix(3)
ErrG = G*G - GetIdentityMatrix(3)
