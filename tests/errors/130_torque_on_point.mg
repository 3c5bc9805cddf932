% AddTorque is a command of frames and bodies (the table of commands, eval/cmd.c)
NewtonianFrame N
Point P
P.AddTorque(3*Nx>)
