Constant a = log(-2)
