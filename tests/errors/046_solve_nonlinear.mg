Variable x
Solve(x^2 - 4, x)
