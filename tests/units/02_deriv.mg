Constant mB = 0.5 kg, k = 40 N/m
Variable s''
s'' = -k*s
Input s = 0.1 m, s' = 0 m/s, tFinal = 1 s
