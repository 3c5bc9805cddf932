% GetInverse (0.9): a singular matrix, exact or numeric; a symbolic matrix beyond 3x3; not square
Constant k, c
Sg = GetInverse([1, 2; 2, 4])
Sk = GetInverse([k, 2*k; c, 2*c])
F = [1, 2, 3, 4, 5; 2, 3, 4, 5, 6; 1, 0, 1, 0, 1; 3, 5, 7, 9, 11; 0, 1, 0, 1, 0]
Sn = GetInverse(F)
Sy = GetInverse([k, 0, 0, 0; 0, k, 0, 0; 0, 0, c, 0; 0, 0, 0, c])
Ns = GetInverse([1, 2, 3; 4, 5, 6])
Dt3 = GetDeterminant([1, 2])
Tr = GetTrace([1, 2; 3, 4; 5, 6])
