NewtonianFrame N
x = Nx> + 1
