Constant g = 9.8
g = 10
