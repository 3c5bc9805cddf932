NewtonianFrame N
x> = Dt(Nx>)
