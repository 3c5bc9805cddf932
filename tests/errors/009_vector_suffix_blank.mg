Constant a
b = a >
