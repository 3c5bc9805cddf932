Variable x'
Constant x
