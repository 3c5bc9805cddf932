Constant x
y = 2 x
