% NAME.m takes a missing value as a name-value argument (10.6), and the warning of 10.1 says so
Constant k
Variable phi''
phi'' = -k*phi
Input phi = 1, tFinal = 1
ODE() decay.m
