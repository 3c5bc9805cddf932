Dyn[1] = 1
Dyn[2] = 2
x = Dyn[3]
