NewtonianFrame N
Constant A = 1, beq = 2
Point B()
A.AddForceDamper(B, beq)
