Variable x''
Constant k = 1 N/m, m = 1 kg
x'' = -k*x/m
Input x = 1 m, x' = 0 m/s, tFinal = 10 m, tStep = 0.1 kg
Output t s, x m
ODE() osc
