Constant a = 0 m/s^2.0E300
Constant b = 1 m^2.5
