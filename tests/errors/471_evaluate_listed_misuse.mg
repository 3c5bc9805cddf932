% EvaluateToNumber, EvaluateAtInput and Input( x ) of language.md 7.7: their misuses
NewtonianFrame N
Point P
Variable x
Constant k, c = 2
Specified s
a = EvaluateToNumber(c*x, 3)
b = EvaluateAtInput(c*x, P = 1)
d = EvaluateAtInput(c*x, w = 1)
e = EvaluateToNumber(c*x, x = k)
f = EvaluateToNumber(c*x)
g = Input(k) + 1
h = EvaluateAtInput(s*x, x = 2)
i = EvaluateToNumber(c*x, x' = 1)
