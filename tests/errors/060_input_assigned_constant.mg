Constant g
g = 9.8
Variable x'
x' = -g*x
Input x = 1, g = 3, tFinal = 1
ODE() decay
