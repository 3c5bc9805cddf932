Constant a = 0 m/s^2.0E300*1.0E300
