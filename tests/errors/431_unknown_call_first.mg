% an unknown function is reported before its arguments, which are not read (Diagnostics)
Variable q'
y = Foo(undeclared, [1, 2; 3, 4])
z = Animat(OFF)
w = sin(cso(q))
