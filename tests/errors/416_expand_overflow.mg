Constant a, b
x1 = a + b
x2 = x1*x1 + a
x3 = x2*x2 + a
x4 = x3*x3 + a
x5 = x4*x4 + a
x6 = x5*x5 + a
x7 = x6*x6 + a
% a coefficient of the expanded x7 (degree 64) is beyond 2^63: reported, not rounded (0.4)
y = Expand(Explicit(x7))
