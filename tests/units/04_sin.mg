Constant L = 2 m
Variable x''
y = sin(L)
