Specified Torq
Variable x'
x' = Torq
Input x = 0, tFinal = 1
ODE() decay
