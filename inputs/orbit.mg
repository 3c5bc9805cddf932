Constant G = 6.67E-11 N*m^2/kg^2, mE = 5.97E24 kg, m = 200 kg
Variable r'', theta''
r'' = r * theta'^2 - G * mE / r^2
theta'' = -2 * theta' * r' / r
Input theta = 0 degrees, theta' = 0.3 rad/hour, r = 42108 km, r' = 0 km/hour
Input tFinal = 48 hours, tStep = 0.2 hours, absError = 1.0E-7
x = r*cos(theta);  y = r*sin(theta)
HConstant = m*r^2*theta'                              % angular momentum of Q about O, part (d)
KePe = 0.5*m*(r'^2 + (r*theta')^2) - G*m*mE/r         % mechanical energy, part (c)
OutputPlot x km, y km
Output t hours, theta degrees, r km, x km, y km, HConstant kg*m^2/sec, KePe Joules
