Variable x''
x'' = x'
x' = x''
