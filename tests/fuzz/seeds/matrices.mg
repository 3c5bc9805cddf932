% seed (issue 24): the matrix algebra of language.md 0.9: products, sums, M/k, M^n, ranges in
% indices, block literals, the matrix functions and GetEigen of a matrix and of a dyadic
NewtonianFrame N
RigidBody B
Constant ks = 100 N/m, ms = 2 kg, cs
Variable x''
B.SetMass( ms )
B.SetInertia( Bcm, 3 kg*m^2, 3 kg*m^2, 5 kg*m^2, 1 kg*m^2, 0 kg*m^2, 0 kg*m^2 )
M = [ms, 0; 0, 2*ms]
K = [2*ks, -ks; -ks, ks]
Cd = [cs, 0; 0, cs]
A = [GetZeroMatrix(2), GetIdentityMatrix(2); -GetInverse(M)*K, -GetInverse(M)*Cd]
S = M*K - ms*K/2 + M^2*K/ms
rr = A[1:2, 3]
ww = A[2, :]
vv = A[:, 1]
Tr = GetTranspose(A)
dd = GetDeterminant(K) + GetTrace(K)^2
ee = GetElement(A, 3, 1) + GetElement(A, 3:4, 1:2)[1, 1]
nn = GetRows(A) + GetColumns(A)
R = GetRows(A, 1, 3:4)
C4 = GetColumns(A, 2)
Dg = GetDiagonalMatrix([1, 2])*ks + GetDiagonalMatrix(2, ks)
dgk = GetDiagonalMatrix(K)
Z = GetDiagonalMatrix(2, 3, x)
W2 = GetEigen( GetInverse(M)*K, V )
Lam = GetEigen( EvaluateToNumber(Evaluate(A, cs = 1)) )
P = GetEigen( I_B_Bcm>> )
Vs = Dot( Bx>, [Bx>, By>; Bz>, Bx>] )
