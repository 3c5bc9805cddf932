% ODE(eqs, unknowns) with an Input value that reads one of the unknowns: X = I*q'' before
% the equations, q'' solved numerically at every step, Input X0 = EvaluateToNumber( X ): the
% C of model_initial used q_dd, declared only where model_solve is called (it did not compile;
% the .m and .py programs stopped on an undefined q_dd); now model_initial solves at the
% initial state first
Variable q''
Constant g = 9.81 m/s^2, L = 1 m, m = 2 kg, I = 2 kg*m^2
X = I*q''
Y = 2*X
Kane = I*q'' + m*g*L*sin(q)
Constant X0, Y0
Input X0 = EvaluateToNumber( X ), Y0 = EvaluateToNumber( Y + X0 )
Input q = 30 deg, q' = 0 rad/s, tFinal = 1 s, tStep = 0.1 s
Output t s, X N*m, X0, Y0
ODE( Kane, q'' )
