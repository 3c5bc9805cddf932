Variable x'
x' = x' + 1
