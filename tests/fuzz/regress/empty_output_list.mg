% found by make mutants MUTANTS_OF=accepted MUTANTS_CC=1 (issue 26): a mutant of tests/e2e/solve_guard.sh's bead with its Output list cut to nothing; its C did not compile (unused parameter col)
% a bead whose constraint cos(q)*q' = v degenerates at q = 90 deg
Variable q'
Constant v = 1 rad/s
SolveDt( cos(q)*q' - v, q' )
Input q = 90 deg, tFinal = 1 s, tStep = 0.1 s
Output
