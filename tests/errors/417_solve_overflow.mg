Variable x, y
% the elimination multiplies 3^39 by 11^18 (beyond 2^63): the solve is reported (0.4)
Solve([3^39*x + 5^27*y - 1, 7^22*x + 11^18*y - 2], x, y)
