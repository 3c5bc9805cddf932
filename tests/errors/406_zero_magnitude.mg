NewtonianFrame N
Variable x''
Constant k = 1 N/m, m = 1 kg
x'' = -k*x/m
Sp = GetMagnitude(x'*Nx> - x'*Nx>)
Sp3 = sqrt(0)*x
Input x = 1 m, x' = 0 m/s, tFinal = 1 s
Output t s, x m, Sp m/s, Sp3 kg
ODE() osc
