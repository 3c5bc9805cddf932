x = Factorial(3)
