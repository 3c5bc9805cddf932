% a range n1:n2 parses as an argument; where a command takes none, it is an error at the range
NewtonianFrame N
Variable q'
w = sin(0:1)
r = Dot(1:2, Nx>)
M = [1, 2; 3, 4]
e = M[1:2, 1]
f = M[2, :]
