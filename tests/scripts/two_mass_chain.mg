% tests/scripts/two_mass_chain.mg - natural frequencies of two masses between three springs (language.md
% 0.9, GetEigen; tests/e2e/matrix_eigen.sh): Kane's equations, the mass and stiffness matrices by D, the
% eigenvalues of GetInverse(M)*K against the closed form (omega^2 = 175/3 and 100 1/s^2 for these values)
% and those of the state matrix of the block literal [0, I; -M^-1*K, -M^-1*C] (+-i*omega, C = 0).
NewtonianFrame N
Particle P1, P2
Constant m1 = 2 kg, m2 = 3 kg, k1 = 100 N/m, k2 = 50 N/m, k3 = 200 N/m
Variable x1'', x2''
P1.SetMass( m1 )
P2.SetMass( m2 )
P1.Translate( No, x1*Nx> )
P2.Translate( No, x2*Nx> )
P1.AddForce( -k1*x1*Nx> )
P2.AddForce( P1, -k2*(x2 - x1)*Nx> )
P2.AddForce( -k3*x2*Nx> )
Dyn = System.GetDynamicsKane()
M = D( Dyn, [x1'', x2''] )
K = D( Dyn, [x1, x2] )
C = D( Dyn, [x1', x2'] )
W2 = GetEigen( GetInverse(M)*K )
% the closed form: (s11 + s22)/2 -+ sqrt(((s11 - s22)/2)^2 + s12)
s11 = (k1 + k2)/m1
s22 = (k2 + k3)/m2
s12 = k2^2/(m1*m2)
Lo = EvaluateToNumber( (s11 + s22)/2 - sqrt(((s11 - s22)/2)^2 + s12) )
Hi = EvaluateToNumber( (s11 + s22)/2 + sqrt(((s11 - s22)/2)^2 + s12) )
Err1 = EvaluateToNumber( (W2[1] - Lo)/Lo )
Err2 = EvaluateToNumber( (W2[2] - Hi)/Hi )
% the state matrix, x' = Sm*x with x = [x1; x2; x1'; x2']
Sm = [GetZeroMatrix(2), GetIdentityMatrix(2); -GetInverse(M)*K, -GetInverse(M)*C]
Lam = GetEigen( Sm )
ErrW1 = EvaluateToNumber( (Lam[3, 2] - sqrt(Lo))/sqrt(Lo) )
ErrW2 = EvaluateToNumber( (Lam[4, 2] - sqrt(Hi))/sqrt(Hi) )
ErrW1n = EvaluateToNumber( (Lam[2, 2] + sqrt(Lo))/sqrt(Lo) )
ErrW2n = EvaluateToNumber( (Lam[1, 2] + sqrt(Hi))/sqrt(Hi) )
Re = GetColumns( Lam, 1 )
% the mode shapes: K*v = omega^2*M*v for each column of V
W2v = GetEigen( GetInverse(M)*K, V )
Res = EvaluateToNumber( K*V - M*V*GetDiagonalMatrix( W2v ) )
