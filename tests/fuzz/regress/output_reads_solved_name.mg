% A name defined with a second derivative before Solve: X = I*q'', then Kane = ... and
% Solve( Kane, q'' ), Output X (and Y, from X) and an Input from it: the program computes X with
% the solved q'' (the definitions as they stand at the ODE statement, language.md 1.4);
% its C once read an undeclared q_dd in model_output
Variable q''
Constant g = 9.81 m/s^2, L = 1 m, m = 2 kg, I = 2 kg*m^2
X = I*q''
Y = 2*X
Kane = I*q'' + m*g*L*sin(q)
Solve( Kane, q'' )
Constant X0
Input X0 = EvaluateToNumber( Y )
Input q = 30 deg, q' = 0 rad/s, tFinal = 1 s, tStep = 0.1 s
Output t s, X N*m, Y, X0
ODE()
