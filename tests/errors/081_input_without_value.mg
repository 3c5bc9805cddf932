Variable x'
x' = -x
Input x, tFinal = 1
ODE() decay
