% spring.mg - a damped spring with a constant that has no value (k): the program needs
% --set k=VALUE. Used by `make valgrind` and as a fuzz seed.
Constant m = 2 kg, b = 0.5 N*s/m
Constant k
Variable x''
x'' = -(k*x + b*x')/m
Input x = 0.1 m, x' = 0 m/s, tFinal = 5 s, tStep = 0.05 s
Output t sec, x m, x' m/s, x''
ODE() spring
