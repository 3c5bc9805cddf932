% tests/scripts/solve_eval.mg - solving and evaluation at compile time (language.md 7.4, 7.7,
% 7.9), run by tests/e2e/solve_eval.sh: the value of `ans = Solve(...)`, the numeric Solve from
% guesses (two roots, two guesses, each converging to the root nearest it), EvaluateAtInput and
% EvaluateToNumber with listed values, Input( x ), GetCoefficient and FactorLinear.
Variable x, y, u, w, q, z
Constant a, b = 3, c = 2 m
Input a = 5                     % a has no declared value: its Input value counts (7.7)
% the symbolic Solve as a value: the column of solutions, x and y stay unknowns
ans = Solve([x + y - a; x - y - b], x, y)
s2 = EvaluateToNumber(ans[2])
still = x + y
% the circle u^2 + w^2 = 25 and the line u - w = 1 meet at (4, 3) and (-3, -4)
r1 = Solve([u^2 + w^2 - 25; u - w - 1], u = 3, w = 2)
r2 = Solve([u^2 + w^2 - 25; u - w - 1], u = -2, w = -3.5)
% sin(q) = 1/2 at 30 and 150 degrees; the statement form defines q
q1 = Solve(sin(q) - 0.5, q = 20 deg)
Solve(sin(q) = 0.5, q = 140 deg)
% the values at compile time: Constant and Input values, the listed ones in their place
e1 = EvaluateToNumber(a*b)
e2 = EvaluateAtInput(a*b, a = 1)
e3 = EvaluateAtInput([a*z; b*z], z = 2)
e4 = EvaluateToNumber(c*z, z = 90 deg)
e5 = EvaluateToNumber(q*180/pi)
h = Input(a)/2
% the coefficients of the listed names' first powers; one expression gives a row
Co = GetCoefficient([a*x + b*x*y + 3; x*y + 2*x], x, y)
Row = GetCoefficient(a*x + 7*y + x^2, x, y)
ShouldBeZero = GetCoefficient([a*x + 2; b*x], y)
% FactorLinear is a simplification command: mathematically equal to its argument
G = a*x + b*x + a*y
FactorLinear(G, x, y)
diff = EvaluateToNumber(G - (a*x + b*x + a*y), x = 1.3, y = 0.7)
% how close the roots are (tests/e2e/solve_eval.sh wants below 1e-12)
err1 = EvaluateToNumber(abs(r1[1] - 4) + abs(r1[2] - 3))
err2 = EvaluateToNumber(abs(r2[1] + 3) + abs(r2[2] + 4))
errq = EvaluateToNumber(abs(q1 - pi/6) + abs(q - 5*pi/6))
