% found by tests/gen (issue 26): `s = x'` before `x' = -x`: the program computed s from x',
% a name its C never declared (x_d); now s is -x, the definitions as they stand at the ODE
Variable x'
s = x'
x' = -x
Input x = 1, tFinal = 1
Output s
