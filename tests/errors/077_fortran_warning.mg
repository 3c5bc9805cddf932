Variable x'
x' = -x
Input x = 1, tFinal = 1
ODE() decay.f
