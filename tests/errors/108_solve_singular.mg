Variable x'', y''
Solve([x'' + y'' - 1; 2*x'' + 2*y'' - 3], x'', y'')
