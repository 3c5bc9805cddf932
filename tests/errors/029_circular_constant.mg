Constant k
k = 2*k
