Variable x''
Input x = 1, x' = 0, tFinal = 1
ODE() osc
