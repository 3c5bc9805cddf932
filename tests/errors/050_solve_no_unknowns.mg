Variable x
Solve(x)
