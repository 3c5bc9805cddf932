% SetDt and SetNoDt of language.md 6.1: what they refuse
NewtonianFrame N
Point P
Variable x'', y''
Constant k = 2
SetDt( k = 3*t )
SetDt( P = t )
SetDt( w = t )
SetDt( x' = t )
SetDt( x )
SetDt( y = y*t )
SetNoDt( x = 2*t, 3 = t )
