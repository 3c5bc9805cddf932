Variable x'
x' = -x
Input x = 1, tFinal = 1
Output t, y = 2*x
ODE() decay
