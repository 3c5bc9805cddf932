% seed (issue 16): the functions of language.md 8 and the symbolic and session commands of 7, 11
Variable x'', y'
Constant a = 2, b = 0.5 rad, h = 3 m
SetUnitSystem(kg, meter, sec)
f1 = sin(x) + cos(x) + tan(x) + asin(b/2) + acos(b/2) + atan(x) + atan2(y, x)
f2 = sinh(x) + cosh(x) + tanh(x) + exp(x) + log(a) + log10(a) + sqrt(a) + Squared(x)
f3 = abs(x) + sign(x) + min(x, y, a) + max(x, y) + floor(a) + ceil(a) + round(a) + int(a)
f4 = sinDegrees(x) + cosDegrees(x) + tanDegrees(x)
f5 = asinDegrees(b/2) + acosDegrees(b/2) + atanDegrees(x) + atan2Degrees(y, x)
g1 = Explicit(f1 + f2)
g2 = Expand((x + a)^3)
g3 = Factor(x^2 + 2*x*a + a^2, x)
g4 = FactorQuadratic(x^2*y + y, x)
d1 = D(f1, x)
d2 = Dt(f2)
d3 = DtDt(f4)
e1 = Evaluate(f3, x = 1, y = 2)
e2 = EvaluateAtInput(a*h)
e3 = EvaluateToNumber(a^2)
Help
Plot x
SetWorkingDirectory here
Run
x'' = -a*x - f3/100
y' = -y + f5/1000
Echo(x'', y', f1)
Input x = 0.1, x' = 0, y = 1, tFinal = 2, tStep = 0.1
OutputPlot t, x, y
Output t, f1, f2
Save functions.all
ODE() functions
Quit
this line is not read
