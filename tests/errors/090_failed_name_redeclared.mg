Constant G = mec
Constant G = 1
x = G
