Constant mB = 0.5 kg, k = 40 N/m
Variable s''
Solve( mB*s'' = k, s'' )
Input s = 0.1 m
