Constant a = 1
y = a + zz
