% the matrix functions of 0.9 given what they do not take: sizes that are not positive integers, rows
% and columns past the end, a diagonal of a matrix that is neither square nor a row, a vector transposed
Constant k
M = [1, 2; 3, 4; 5, 6]
Z = GetZeroMatrix(0)
I = GetIdentityMatrix(2, 1.5)
R = GetRows(M, 2:4)
C = GetColumns(M, 3)
D = GetDiagonalMatrix(M)
X = GetDiagonalMatrix(2, [1, 2])
E = GetElement(M, 4, 1)
F = GetElement(M, 1:2, 2:3)
NewtonianFrame N
G = GetTranspose(Nx>)
