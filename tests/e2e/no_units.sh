#!/bin/sh
# tests/e2e/no_units.sh - a script with no units at all (language.md 9.6): written without units
# on purpose, as many of MotionGenesis's course samples are, so its dimensions are not checked
# (as with --units=off) and mgc says so once, with a note at the first place a check would have
# reported; angle and time units alone (deg, rad, s, sec, min, hour) do not count; one unit of
# mass or length anywhere, or a SetUnitSystem, makes it a script with units, checked as before;
# an explicit --units=error restores the check.
set -u
. "$(dirname "$0")/lib/common.sh"

# a particle pushed along Nx>: numbers without units, a mass of 2 and a force g, with angles in
# deg and times in sec (which do not count)
cat > nou.mg <<'EOF'
% written without units, as course samples are
NewtonianFrame N
Particle       Q
Constant       g, c
Variable       x'', q'
Q.SetMass( 2 )
Q.Translate( No, x*Nx> )
Q.AddForce( No, g*Nx> - c*x'*Nx> )
Zero = Dot( Q.GetDynamics(), Nx> )
Solve( Zero, x'' )
q' = sin(t)
E = Q.GetKineticEnergy() + x
Input          x = 1, x' = 0, q = 30 deg, g = 9.8, c = 0.5
Input          tFinal = 2 sec, tStep = 0.5 sec
Output         t sec, x, x', q deg, E
ODE()          nou
EOF
"$mgc" nou.mg >out.txt 2>err.txt; rc=$?
check "no units: compiles (exit $rc), ./nou built" test $rc -eq 0 -a -x nou
check "  ... one diagnostic, the note at the first place a check would have reported (SetMass( 2 ))" \
    test "$(grep -c ': note: \|: error: \|: warning: ' err.txt)" = 1
check "  ... nou.mg:6:12: note: this script gives no units, so its dimensions are not checked" \
    grep -qx "nou.mg:6:12: note: this script gives no units, so its dimensions are not checked" err.txt
./nou -q --no-plot 2>run.txt
check "  ... ./nou runs: x(2) = 1 + solution of 2 x'' = 9.8 - 0.5 x' (to 1e-6)" awk '
    NR > 5 && $1 == "2.000000E+00" { k = 0.25; a = 4.9 / k; x = 1 + a * 2 - a / k * (1 - exp(-k * 2))
        d = $2 - x; ok = d * d < 1e-12 } END { exit !ok }' nou.1

# --units=error restores the check: the dimension errors and the note about --units=warn
"$mgc" --check --units=error nou.mg >/dev/null 2>err2.txt; rc=$?
check "--units=error: exit 1 (got $rc)" test $rc -eq 1
check "  ... SetMass expects a mass (kg), not noUnits" \
    grep -qx "nou.mg:6:12: error: SetMass expects a mass (kg), not noUnits" err2.txt
check "  ... the note of --units=warn, not the no-units note" \
    sh -c 'grep -q "note: the check can be relaxed with --units=warn" err2.txt && ! grep -q "gives no units" err2.txt'

# one unit of length: a script with units, checked as before (SetMass( 2 ), then the force)
sed 's/^Input          x = 1,/Input          x = 1 m,/' nou.mg > one.mg
"$mgc" --check one.mg >/dev/null 2>err3.txt; rc=$?
check "x = 1 m: exit 1 (got $rc), the errors of a script with units" test $rc -eq 1
check "  ... one.mg:6:12: error: SetMass expects a mass (kg), not noUnits" \
    grep -qx "one.mg:6:12: error: SetMass expects a mass (kg), not noUnits" err3.txt
check "  ... followed by the note of --units=warn, and no no-units note" \
    sh -c 'test "$(sed -n 4p err3.txt)" = "one.mg:6:12: note: the check can be relaxed with --units=warn" && ! grep -q "gives no units" err3.txt'
# the same with SetUnitSystem and no unit at all
sed 's/^NewtonianFrame N$/SetUnitSystem  kg, m, s\nNewtonianFrame N/' nou.mg > sys.mg
"$mgc" --check sys.mg >/dev/null 2>err4.txt; rc=$?
check "SetUnitSystem kg, m, s and no unit: exit 1 (got $rc), checked" \
    sh -c "test $rc -eq 1 && grep -q 'error: SetMass expects a mass (kg), not noUnits' err4.txt && ! grep -q 'gives no units' err4.txt"
# a unit of mass on a constant counts too: then sin(t) is the sine of a time
sed -e 's/^Q.SetMass( 2 )$/Q.SetMass( m )/' -e 's/^Constant       g, c$/Constant       g, c, m = 2 kg/' nou.mg > kg.mg
"$mgc" --check kg.mg >/dev/null 2>err5.txt; rc=$?
check "m = 2 kg: exit 1 (got $rc), sin(t) is the sine of a time" \
    sh -c "test $rc -eq 1 && grep -q 'error: the argument of sin must be dimensionless, not s' err5.txt && ! grep -q 'gives no units' err5.txt"
# --units=warn and off stay as they were: warnings, nothing
"$mgc" --check --units=warn nou.mg >/dev/null 2>err6.txt; rc=$?
check "no units, --units=warn: exit 0 (got $rc), warnings, no note" \
    sh -c "test $rc -eq 0 && grep -q 'warning: SetMass expects a mass' err6.txt && ! grep -q 'note:' err6.txt"
"$mgc" --check --units=off nou.mg >/dev/null 2>err7.txt; rc=$?
check "no units, --units=off: exit 0 (got $rc), no diagnostic" test $rc -eq 0 -a ! -s err7.txt
# a script without units and without any mismatch: no note
printf 'Variable x\047\nx\047 = -x\nInput x = 1, tFinal = 1 sec\nOutput t sec, x\nODE() clean\n' > clean.mg
"$mgc" --check clean.mg >/dev/null 2>err8.txt
check "no units and nothing a check would report: no note" test ! -s err8.txt
exit $fail
