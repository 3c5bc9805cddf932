% language.md 0.2: a name is declared once in each namespace, in any case; Constant b beside
% RigidFrame B is valid, Point b is not; RigidFrame T is valid, Constant t is not
NewtonianFrame N
RigidFrame B
Constant b = 1
Point b
RigidFrame T
Constant t
