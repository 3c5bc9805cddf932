% GetCoefficient of language.md 7.9: the names must be symbols, the equations scalars
NewtonianFrame N
Variable x, y
Constant k = 2
Ex = x + y
C1 = GetCoefficient(k*x + y, x^2)
C2 = GetCoefficient(x*Nx>, x)
C3 = GetCoefficient(k*x, Ex)
C4 = GetCoefficient(k*x, pi)
C5 = GetCoefficient(k*x)
