Constant a = (1 + 2
