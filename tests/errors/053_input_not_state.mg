Variable x'
x' = -x
Input x = 1, x' = 2, tFinal = 1
ODE() decay
