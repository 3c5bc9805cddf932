% Diagnostics come in the order of the statements (language.md, "Diagnostics"): the parser's
% errors (lines 8, 11, 12) among eval's (lines 7, 10), dimension errors (line 6) after all others
NewtonianFrame N
Constant k = 2 N/m, L = 1 m
Variable q''
u = k + L
x = zz + 1
y = (k +
q'' = -k*q + ww
q'' = -k*q + vv
z = 3 +* 2
w = k $ 2
