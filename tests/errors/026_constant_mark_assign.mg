Constant g
g' = 1
