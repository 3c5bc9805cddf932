% tests/scripts/matrix_algebra.mg - the matrix algebra of language.md 0.9, each result against its
% value by hand (tests/e2e/matrix_algebra.sh): sums, products, M/k, M^2, ranges in indices, blocks,
% and the functions GetTranspose, GetDeterminant, GetTrace, GetInverse, GetElement, GetRows,
% GetColumns, GetIdentityMatrix, GetZeroMatrix, GetDiagonalMatrix.
Constant p, q
A = [1, 2; 3, 4]
B = [0, 1; 1, 0]
Sum = A + B
Dif = A - 2*B
Prod = A*B
Half = A/2
Sq = A^2
Fib = [1, 1; 1, 0]^7
Row = [1, 2, 3]
Col = [4; 5; 6]
Inner = Row*Col
Outer = Col*Row
Arr[1] = 7
Arr[2] = 8
Arr[3] = 9
ArrSum = Arr + Col
ArrRow = Arr*Row
Part = Arr[2:3]
% symbolic
S = [p, q; -q, p]
SSt = S*GetTranspose(S)
detS = GetDeterminant(S)
trS = GetTrace(S)
invS = GetInverse(S)
% exact 3x3 and 4x4
T3 = [2, 0, 1; 1, 3, 2; 1, 1, 2]
detT3 = GetDeterminant(T3)
invT3 = GetInverse(T3)
I3 = invT3*T3
T4 = [2, 1, 0, 0; 1, 2, 1, 0; 0, 1, 2, 1; 0, 0, 1, 2]
detT4 = GetDeterminant(T4)
H4 = [1, 1/2, 1/3, 1/4; 1/2, 1/3, 1/4, 1/5; 1/3, 1/4, 1/5, 1/6; 1/4, 1/5, 1/6, 1/7]
detH4 = GetDeterminant(H4)
% beyond 12x12 the determinant of the numbers
det13 = GetDeterminant(GetDiagonalMatrix(13, 3))
% numeric inverse of a 5x5
F5 = [4.1, 1.2, 0.3, 0, 2; 1, 5.5, 1, 0.2, 0; 0.7, 1, 6, 1, 0.4; 0, 0.3, 1, 7.2, 1; 2, 0, 0.4, 1, 8]
R5 = GetInverse(F5)*F5 - GetIdentityMatrix(5)
L5 = F5*GetInverse(F5) - GetIdentityMatrix(5)
% blocks and ranges
Blk = [GetZeroMatrix(2), GetIdentityMatrix(2); -A, -B]
Low = Blk[3:4, 1:2]
Row2 = Blk[2, :]
Col3 = Blk[:, 3]
Mid = Blk[2:3, 2:3]
Stack = [Col; Arr]
Side = [Col, Arr, 2*Col]
Border = [A, Col[1:2]; Row[1:2], 7]
% the functions
e1 = GetElement(Blk, 3, 2)
e2 = GetElement(Arr, 2)
e3 = GetElement(Blk, 1:2, 3:4)
e4 = GetElement(Arr, 2:3)
nr = GetRows(Side)
nc = GetColumns(Side)
Rsel = GetRows(Blk, 4, 1:2)
Csel = GetColumns(Blk, 3:4, 1)
Id23 = GetIdentityMatrix(2, 3)
Id3 = GetIdentityMatrix(3)
Z32 = GetZeroMatrix(3, 2)
Z2 = GetZeroMatrix(2)
Dg = GetDiagonalMatrix(Arr)
DgRow = GetDiagonalMatrix(Row)
DgOf = GetDiagonalMatrix(T3)
Dx = GetDiagonalMatrix(3, p)
Dxy = GetDiagonalMatrix(2, 3, q)
% matrices of vectors: Dot and Cross with a vector element by element, a product with scalars
NewtonianFrame N
Vs = [Nx>, p*Ny>; Nz>, Nx> + Ny>]
DotV = Dot( Nx>, Vs )
CrossV = Cross( Vs, Nz> )
ProdV = [1, 2; 3, 4]*Vs
