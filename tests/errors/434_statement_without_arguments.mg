% a command written as a statement, alone: its usage; a known method on a value that is no
% object: which objects take it
Solve
SolveSetInput
NewtonianFrame N
Point No2
k = 3
k.Translate(No, Nx>)
