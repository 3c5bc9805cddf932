% abs() in an equation of motion: its derivative sign() appears only in the Jacobian, whose C
% called mg_sign without its definition (implicit declaration; the program did not link;
% found by tests/gen)
Constant k = 4
Variable x', y'
x' = -k*x + 0.01*abs(y)
y' = -y
Input x = 0.1, y = 0.2, tFinal = 1
