Constant k = 2, m = 3
Constant wn = sqrt(k/m) 1/s
