Constant a = 1.0E300*1.0E300
