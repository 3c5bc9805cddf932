Constant L = 2 m
Variable q''
z = L^q
