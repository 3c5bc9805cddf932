Constant a = 1.0E400
