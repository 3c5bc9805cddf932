Variable x'
x' = -x
Input x = 1
ODE() decay
