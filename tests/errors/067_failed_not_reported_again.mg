x = zz
y = x + 1
Variable v
v = x
