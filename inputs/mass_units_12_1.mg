% Problem 12.1: the eight mass units, each converted to kg (sort them by size).
Constant  ozm = 1 oz_m, gram = 1 g, metricTon = 1 metric_ton, kilogram = 1 kg
Constant  milligram = 1 mg, usTon = 1 ton, slug = 1 slug, lbm = 1 lb_m
Echo( EvaluateToNumber(milligram), EvaluateToNumber(gram), EvaluateToNumber(ozm), EvaluateToNumber(lbm) )
Echo( EvaluateToNumber(kilogram), EvaluateToNumber(slug), EvaluateToNumber(usTon), EvaluateToNumber(metricTon) )
