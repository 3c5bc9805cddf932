% tests/scripts/setdt_responses.mg - the responses of SetDt and SetNoDt (language.md 6.1), run by
% tests/e2e/setdt.sh: SetDt prints x and each derivative up to x's declared order; the names stay
% in what follows; SetNoDt defines x alone; SetDt of a name defined before warns as 0.7 says.
Variable x'', y'', z''
Constant R = 2, w = 3
SetDt( x = R*cos(w*t) )
SetNoDt( y = R*t^2 )
v = x' + y'
SetDt( z = R*t^3, y = t )
