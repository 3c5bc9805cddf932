% language.md, "Diagnostics": the name of a call comes first; a LATER call with name = value
% arguments, a range or a word gives its LATER message, nothing about its arguments
NewtonianFrame N
RigidBody B
x = Spline(a = 1)
Zee(F, x = 0)
randomInteger(F, 0:1, x = 0)
B.AddForceLinearActuator(No, c, ON)
y = sin(Factorial(undeclared))
