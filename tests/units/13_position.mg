NewtonianFrame N
Particle Q
Constant Tm = 2 s, L = 1 m    % a length too: with time units alone nothing is checked (9.6)
Q.Translate( No, Tm*Nx> )
