Variable x'
x' = -x
Input x = 1, tInitial = 2, tFinal = 1
ODE() decay
