x = 1 +
Constant a = 1.2.3
y = zz
z = sqrt(-1)
