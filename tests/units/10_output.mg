Variable s'
s' = 0
Input s = 0 m, tFinal = 1 s
Output t sec, s deg
