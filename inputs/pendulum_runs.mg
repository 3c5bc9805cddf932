% A simple pendulum run twice (language.md 10.3): from 10 deg, then, after Input :=, from
% 170 deg with a damper.  One program named after the file performs both runs; each writes
% its own tables, small/pendulum.1 and large/pendulum.1.
Constant   g = 9.81 m/s^2, L = 1 m, b = 0.5 1/s
Variable   theta''
Specified  damping
damping = 0
theta'' = -g/L*sin(theta) - damping*theta'
Input      theta = 10 deg, theta' = 0 rad/s, tFinal = 4 s, tStep = 0.05 s
Output     t s, theta deg, theta' deg/s
ODE() small/pendulum
damping := b
Input      theta := 170 deg
ODE() large/pendulum
