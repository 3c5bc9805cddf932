Variable x''
Constant k{1:2} = 100 N/m
y = k1*x + k2
z = 2*k1
w = q
