% language.md, "Diagnostics": one mistake, one message.  A failed element assignment is not
% reported again where the element is used (`was never assigned`); the variables of a failed
% command are not reported undefined by the ODE statements; a variable that no equation defines,
% and a SolveSetInput that cannot be solved, are reported once, not once per ODE statement
NewtonianFrame N
RigidBody      B
Variable       e0', e1', e2', e3', x', y', z'
Dyn[1] = x' + x
Dyn[2] = Fooo( x )
K = Dyn[2] + Dyn[1]
B.SetFooODE( N, e0, e1, e2, e3 )
Solve( Dyn[1], x' )
z = 2*t
Zero[1] = x + z - 1
Zero[2] = x - z
SolveSetInput( Zero, x = 0.1, z = 0.2 )
Input          e0 = 1, e1 = 0, e2 = 0, e3 = 0, tFinal = 1
Output         t, Dyn[2]
ODE()          a
ODE()          b
ODE()          c
