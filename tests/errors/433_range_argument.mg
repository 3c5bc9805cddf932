% a range n1:n2 parses as an argument; where a command takes none, it is an error at the range;
% in an index (0.9) a range must lie inside the matrix and must not be empty
NewtonianFrame N
Variable q'
w = sin(0:1)
r = Dot(1:2, Nx>)
M = [1, 2; 3, 4]
e = M[1:3, 1]
f = M[2, 2:1]
g = M[1:2, :]
