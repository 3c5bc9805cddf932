Variable x'
x' = -x
Input x = 1, tFinal = 1, absError = 1.0E-6 s
ODE() decay
