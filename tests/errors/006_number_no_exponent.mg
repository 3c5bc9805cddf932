Constant a = 2e
