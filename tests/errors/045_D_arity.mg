Variable q
x = D(q)
