Constant a & = 1
