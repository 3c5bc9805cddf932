Variable s'
s'' = 1
