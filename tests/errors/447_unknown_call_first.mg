% language.md, "Diagnostics": the name of a call comes first; an unknown call with name = value
% arguments, ranges or the words ON and OFF says the name is unknown, nothing about its
% arguments (never "unexpected '='" or "'OFF' is not declared"); also as a method, inside an
% expression, and for an Autolev 4.1 call in a MotionGenesis file
NewtonianFrame N
RigidBody B
SetAutoFoo( OFF )
Randomize( seed = 3, 1:4, ON )
B.SetFoo( N, x = 1, OFF )
y = 2*Fooo( q = 1, 2:3 )
z = B.GetFoo( N, ON ) + 1
w := SIMPROT( N, B, 3, q = 1 )
