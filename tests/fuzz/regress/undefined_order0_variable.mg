% found by tests/gen (issue 26): `Variable x', O` with `x' = -x + O` and no equation for O:
% mgc accepted it and its C used O without declaring it (the C did not compile); now
% "no equation defines 'O'" at its declaration
Variable x', O
x' = -x + O
Input x = 1, tFinal = 1
