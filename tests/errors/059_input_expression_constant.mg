Constant k = 2, wn = sqrt(k)
Variable x'
x' = -wn*x
Input x = 1, wn = 3, tFinal = 1
ODE() decay
