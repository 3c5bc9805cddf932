Constant pi = 3
