Constant a = 0^-1
