Variable x
y = cso(x)
z = atna2(x, 1)
w = Sqrtt(x)
