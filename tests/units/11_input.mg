Variable s''
s'' = 0
Input s = 0 m, s' = 1 sec, tFinal = 1 s
