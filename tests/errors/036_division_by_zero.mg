Constant a = 1/0
