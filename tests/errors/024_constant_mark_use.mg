Constant Len = 0.8 m
x = Len'
