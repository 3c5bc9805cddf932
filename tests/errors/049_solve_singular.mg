Variable x, y
Solve(y - 1, x)
