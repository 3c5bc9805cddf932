% language.md 0.2: a name in an expression is a quantity; only the point G has this name
NewtonianFrame N
Point G
Constant k = 2
x = k*g
