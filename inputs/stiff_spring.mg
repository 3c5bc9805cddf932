% A stiff system: a block on a very stiff, heavily damped spring (time constants 1 ms and
% 0.1 s), started away from equilibrium.  Run it with --method bdf: the program supplies
% BDF's Newton iteration with the symbolic Jacobian of its right-hand side.
Constant   m = 1 kg, k = 1.0E4 N/m, b = 1.0E3 N*s/m
Variable   x''
x'' = -(k*x + b*x')/m
Input      x = 0.1 m, x' = 0 m/s
Input      tFinal = 50 s, tStep = 1 s
Output     t s, x m, x' m/s
