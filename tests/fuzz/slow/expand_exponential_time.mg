% Expand of a polynomial of degree 128 in a and b (129 terms): mgc takes 11 s and 1 GB, 100 s
% in the sanitized fuzzer (and more than 100 s and 3 GB with x10). language.md 0.12: never
% hang; a result beyond 10^8 nodes is "expression too large", and this one is small.
Constant a, b
x1 = a + b
x2 = x1*x1 + a
x3 = x2*x2 + a
x4 = x3*x3 + a
x5 = x4*x4 + a
x6 = x5*x5 + a
x7 = x6*x6 + a
x8 = x7*x7 + a
y = Expand(Explicit(x8))
