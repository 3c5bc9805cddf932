Variable phi''
Variable x''
Solve([x'' - 1; phi''^2 - 1], x'', phi'')
