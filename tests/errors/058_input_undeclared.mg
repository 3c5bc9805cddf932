Variable x'
x' = -x
Input x = 1, tFinal = 1, y = 3
ODE() decay
