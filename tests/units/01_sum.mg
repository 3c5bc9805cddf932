Constant c = 0.6 N*s/m, k = 40 N/m
Variable s''
F = c*s + k*s
Input s = 0.1 m
