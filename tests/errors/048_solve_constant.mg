Constant k
Variable x
Solve(k*x - 1, k)
