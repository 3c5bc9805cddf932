	x = zz
