% blowup.mg - x' = x^2 with x(0) = 1 reaches infinity at t = 1: the program stops there
% with `blowup: error at t = ...` and exits 1. Used by `make valgrind` and as a fuzz seed.
Variable x'
x' = x^2
Input x = 1, tFinal = 2, tStep = 0.01
ODE() blowup
