NewtonianFrame N
NewtonianFrame M
