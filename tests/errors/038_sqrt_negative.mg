Constant a = sqrt(-4)
