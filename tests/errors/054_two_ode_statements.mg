Variable x'
x' = -x
Input x = 1, tFinal = 1
ODE() a
ODE() ../b
Input x := 2
ODE() a
