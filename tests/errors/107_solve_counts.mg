Variable x'', y''
Solve([x'' - 1; y'' - 2; x'' + y''], x'', y'')
