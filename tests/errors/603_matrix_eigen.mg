% GetEigen (0.9): a symbolic matrix, a matrix that is not square, eigenvectors of complex eigenvalues,
% a second argument that is no name, a vector
Constant m, k = 100 N/m
E1 = GetEigen([k, m; m, k])
E2 = GetEigen([1, 2, 3; 4, 5, 6])
E3 = GetEigen([0, 1; -1, 0], V)
E4 = GetEigen([1, 0; 0, 2], 3*m)
NewtonianFrame N
E6 = GetEigen(Nx>)
