# tests/e2e/lib/energy_chain.sh - energy_chain TIMES: the 3-D chain of 6 links (bench/gen_chain.sh)
# that io_exprs.sh and targets_io_exprs.sh run, with its energies as outputs, KE = 0.3 J set by
# SolveSetInput, E0 from EvaluateToNumber and the drift KE + PE - E0; TIMES is its Input line of
# tFinal, tStep and the tolerances.  Writes chain.mg and energy_chain.mg in the current directory.
energy_chain() {
    sh "$top/bench/gen_chain.sh" chain3d 6 ode energy_chain > chain.mg || return 1
    awk -v times="$1" '
/^Input  q1 = / { print "Input  q1 = 0.2992 rad, q1'"'"' = 0.5 rad/s"; next }
/^Input  tFinal/ { print times; next }
/^Output / {
    print "KE = System.GetKineticEnergy()"
    print "PE = System.GetForceGravityPotentialEnergy( -g*Nz>, No )"
    print "Constant       Ekin = 0.3 J, E0"
    print "SolveSetInput( KE - Ekin, q1'"'"' = 0.5 rad/s )"
    print "Input  E0 = EvaluateToNumber( KE + PE )"
    print "Drift = KE + PE - E0"
    print "Output t s, KE J, PE J, Drift J"
    next }
{ print }' chain.mg > energy_chain.mg
}
