Constant L = 2 m, Tm = 3 s
z = atan2(L, Tm)
