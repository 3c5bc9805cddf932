#!/bin/sh
# tests/e2e/names_files.sh - names and files of language.md 0.2, 0.3, 10.1, 10.4 and 11.2:
#   a quantity called `system` (0.3: MotionGenesis's four-bar sample assigns system[1] = ...),
#     while System.GetKineticEnergy() still means the system object;
#   Animate( N, No, B ) with a constant b: objects and quantities are two namespaces (0.2);
#   Animate's lists numbered in statement order together with the Output and OutputPlot lists
#     (11.2: an Animate before an OutputPlot writes its tables first), and with no Output at
#     all NAME.1 the default table, Animate's files from NAME.2;
#   integStep, an older spelling of tStep (10.1);
#   NAME.in with each text cut to its field: '|' at column 59 (10.4).
set -u
. "$(dirname "$0")/lib/common.sh"

# a pendulum B (a rod of length L about Nz>) with a damper b, its equation in `system`
cat > pend.mg <<'EOM'
NewtonianFrame N
RigidBody      B
Constant       L = 1 m, g = 9.8 m/s^2, b = 0.1 N*m*s/rad
Constant       zetaConstraintStabilize = 1 noUnits, k = 2 kg*m^2/s^2/rad^2/m
Variable       q''
B.SetMass( m = 2 kg )
B.SetInertia( Bcm, 0 kg*m^2, 0 kg*m^2, 0 kg*m^2 )
B.RotateZ( N, q )
Bcm.Translate( No, L*Bx> )
Bo.Translate( Bcm, 0> )                            % B's origin at its mass centre, for Animate
System.AddForceGravity( g*Nx> )
B.AddTorque( -b*zetaConstraintStabilize*q'*Bz> )
system[1] = Dot( Nz>, B.GetDynamics( No ) )
KE = System.GetKineticEnergy()
Solve( system, q'' )
Input          q = 30 deg, q' = 0 rad/s, tFinal = 1 s, integStep = 0.02 s
Animate( N, No, B )
OutputPlot     t s, q deg
Output         t s, q deg, KE J, k*L
ODE()          pend
EOM
"$mgc" --echo pend.mg >echo.txt 2>err.txt
check "system[1] = ..., Animate(N, No, B) with a constant b: no diagnostic" test $? -eq 0 -a ! -s err.txt
check "  ... system[1] is a quantity (its response)" grep -q '^-> ([0-9]*) system\[1\] = ' echo.txt
check "  ... KE = System.GetKineticEnergy() is the system's: L^2*m*q'^2/2" grep -Eq "^-> \([0-9]+\) KE = L\^2\*m\*q'\^2/2$" echo.txt
check "  ... Solve( system, q'' )" grep -Eq "^-> \([0-9]+\) q'' = " echo.txt
./pend -q --no-plot 2>err.txt
check "./pend runs" test $? -eq 0 -a ! -s err.txt
check "Animate( N, No, B ) first: pend.1 is B's (t, P_No_Bo[1] ...)" test "$(sed -n 3p pend.1 | tr -s ' ' | cut -d' ' -f2-3)" = "t P_No_Bo[1]"
check "  ... OutputPlot after it: pend.2, with its plot script pend.2.plt" test -f pend.2.plt -a ! -e pend.1.plt
check "  ... pend.2's columns: t, q" test "$(sed -n 3p pend.2 | tr -s ' ')" = "% t q"
check "  ... Output last: pend.3 (t, q, KE, k*L)" test "$(sed -n 3p pend.3 | tr -s ' ')" = "% t q KE k*L"
check "  ... no pend.4" test ! -e pend.4
check "integStep = 0.02 s: 51 rows to t = 1 s" test "$(awk 'NR > 5' pend.3 | wc -l)" -eq 51
check "  ... the second row at t = 0.02" test "$(awk 'NR == 7 { print $1 }' pend.3)" = "2.000000E-02"
check "  ... B's rows are the same times" test "$(awk 'NR > 5 { print $1 }' pend.1 | tr '\n' ' ')" = "$(awk 'NR > 5 { print $1 }' pend.3 | tr '\n' ' ')"
check "  ... Bo at L along Bx>: P_No_Bo[1] = L*cos(q) at t = 0" test "$(awk 'NR == 6 { print $2 }' pend.1)" = "8.660254E-01"
# NAME.in: '|' at column 59 in every line, long texts cut to their fields
check "pend.in written (Animate)" test -s pend.in
check "  ... zetaConstraintStabilize written zetaConstraintStabili" \
    grep -q '^Constant             zetaConstraintStabilinoUnits         |  1$' pend.in
check "  ... a unit of 18 characters cut to 16: kg*m^2/s^2/rad^2" grep -q '^Constant             k                    kg\*m^2/s^2/rad^2|  2$' pend.in
check "  ... '|' at column 59 on every line of a value" awk '/\|  / && substr($0, 59, 3) != "|  " { bad = 1 } END { exit bad }' pend.in
check "  ... integStep's value: Integration Step 0.02 s" grep -q '^Integration Step     tStep                s               |  0.02$' pend.in

# no Output at all: NAME.1 the default table (t and the states), Animate's from NAME.2
sed -e '/^OutputPlot/d' -e '/^Output /d' pend.mg > anim.mg
"$mgc" anim.mg 2>err.txt && ./pend -q --no-plot --out noout 2>>err.txt
check "no Output: compiles and runs" test $? -eq 0 -a ! -s err.txt
check "  ... pend.1 the default table: t, q, q'" test "$(sed -n 3p noout/pend.1 | tr -s ' ')" = "% t q q'"
check "  ... pend.2 B's animation" grep -q 'P_No_Bo\[1\]' noout/pend.2
check "  ... no pend.3" test ! -e noout/pend.3
exit $fail
