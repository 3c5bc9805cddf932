% found by the mutation test through gcc (issue 26, make mutants MUTANTS_OF=accepted MUTANTS_CC=1):
% an Output with no column, the only list, was accepted and its C did not compile (model_output's
% parameter col unused, and a list of no names); language.md 10.2 gives a list one column at least
Variable q'
Constant v = 1 rad/s
SolveDt( cos(q)*q' - v, q' )
Input q = 60 deg, tFinal = 1 s, tStep = 0.1 s
Output
OutputPlot   % nothing to plot
PlotOutput
Output t s, q deg
