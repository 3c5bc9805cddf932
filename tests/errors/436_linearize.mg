% language.md 7.9: the misuse of Linearize, Linearize0, Linearize1 and GetTaylorSeries
NewtonianFrame N
Variable q'', p''
Constant k
z = q + 1
p' = 2*q
I>> = Nx>*Nx>
E1 = Linearize( sin(q) )
E2 = Linearize( sin(q), sin(q) = 0 )
E3 = Linearize1( sin(q), z = 0 )
E4 = Linearize( sin(q), q = 0, q = 1 )
E5 = Linearize0( sin(q), p' = 0 )
E6 = GetTaylorSeries( sin(q), q = 0 )
E7 = GetTaylorSeries( sin(q), 3:1, q = 0 )
E8 = GetTaylorSeries( sin(q), 0.5:1, q = 0 )
E9 = Linearize( 1/q, q = 0 )
E10 = Linearize( I>>, q = 0 )
E11 = Linearize( sin(q), q := 0 )
E12 = Linearize( sqrt(q), q )
E13 = GetTaylorSeries( sin(q), :, q )
E14 = Linearize( sin(q), pi = 3 )
