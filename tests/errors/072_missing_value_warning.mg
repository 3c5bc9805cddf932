Constant k
Variable x'
x' = -k*x
Input x = 1, tFinal = 1
ODE() decay
