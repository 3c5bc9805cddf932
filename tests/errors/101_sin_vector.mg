NewtonianFrame N
x = sin(Nx>)
