Constant a = atan2(1)
