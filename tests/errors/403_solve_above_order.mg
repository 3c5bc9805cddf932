Variable phi', x'
Solve(phi' + x, phi'')
w = phi''
Zero = x'' + phi
Solve(Zero, x'')
