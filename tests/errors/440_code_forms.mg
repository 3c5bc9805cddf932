% language.md 11.2: Code ODE() NAME is the ODE statement; Code Algebraic( ... ) and
% Code Nonlinear( ... ) are LATER, whatever their arguments (name = value, ranges, ON/OFF:
% the name comes first); any other Code form is an unknown statement
Variable x'
x' = -x
Code Algebraic( Eq = 0, x = 1 m, 1:2, ON ) alg.m
Code Nonlinear( Eq, x = 2, OFF ) nl.c
Code Nonlinar( Eq, x ) nl.c
Input x = 1, tFinal = 1
Code ODE() codeforms
