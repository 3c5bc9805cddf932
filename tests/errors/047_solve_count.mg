Variable x, y
Solve(x + y, x, y)
