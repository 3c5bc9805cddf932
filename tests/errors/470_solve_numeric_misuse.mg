% the numeric Solve of language.md 7.4: its misuses
Variable x, y, z'
Constant k, c = 2
Solve([x^2 - 1; y - 2], x = 1, y)
Solve(x^2 + 1, x = 0.5)
Solve(x^2 - k, x = 1)
Solve(x^2 - c, x = k)
SolveDt(z' - c, z' = 1)
Solve([x^2 - 1; y - 2], x = 1)
