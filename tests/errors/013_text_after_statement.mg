Constant a = 1)
