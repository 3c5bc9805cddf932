% GetPartialVelocity(N) without a speed: one partial per independent generalized speed (7.8),
% the defaults of 1.6 included; with none at all (x is of order 1), the error of 7.2
NewtonianFrame N
Particle Q
Variable x'
Q.Translate(No, x*Nx>)
pv = Q.GetPartialVelocity(N)
