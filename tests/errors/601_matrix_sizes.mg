% matrix algebra (0.9): sizes that do not agree, in products, sums, powers, block literals and a range
A = [1, 2, 3; 4, 5, 6]
B = [1, 2; 3, 4]
P = A*B
S = A + B
Q = A^2
R = B^(-1)
Dv = B/A
U = [A, B; B, B]
V = [A; B]
W = [A, GetIdentityMatrix(3)]
Wv = A[:]
