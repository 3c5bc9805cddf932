% language.md 7.5: D of a column or row of functions is the Jacobian; a 2x2 matrix is neither
Variable x, y
M = D([x, y; y, x], [x, y])
