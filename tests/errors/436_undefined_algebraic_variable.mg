% found by tests/gen (issue 26): a variable without derivative marks that no equation defines,
% used in an equation of motion and given an Input value; the C used a name it never declared
Variable x', O
x' = -x + O
Input O = 2
Input x = 1, tFinal = 1
ODE() u1
ODE() u2
