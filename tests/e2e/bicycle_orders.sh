#!/bin/sh
# tier: slow
# tests/e2e/bicycle_orders.sh - the Whipple bicycle's rolling constraints in any order (issue 25,
# language.md 7.4): Solve and SolveDt solve by blocks (eval/solve.c: the block triangular form,
# Cramer's rule within a block), so no order of the rows divides by a coefficient that vanishes
# where the front wheel touches the ground.  Until then only the orders Ay Az Ax and Az Ay Ax of
# the front wheel's rows worked: Ax Ay Az stopped at t = 0 ('Speed' not finite), Ay Ax Az gave
# wrong rates at every consistent state.
#  1. inputs/whipple_bicycle.mg with the front wheel's three rows in each of the 6 orders, 5 s at
#     4.6 m/s after a lean rate of 0.5 rad/s (relError = absError = 1e-12): 501 rows, the first
#     row's Speed 4.6 m/s, the energy drift below 1e-8 of the energy, the front contact within
#     1e-9 m of the ground.  Measured: drift 2e-14 relative, contact within 5e-13 m.
#  2. From a lean of 0.1 rad and a steer of 0.2 rad (SolveSetInput puts the front wheel on the
#     ground): the first row is the same in every order, Speed 4.601961 m/s (thetaB' = -0.0065
#     rad/s), energy 1822.376 J.
#  3. The two-statement form (SolveDt of the rear rows, then of the front rows for psi', thetaB',
#     thetaF') with the front rows in the natural order Ax Ay Az, which broke both ways: the
#     same checks.
set -u
. "$(dirname "$0")/lib/common.sh"
src="$top/inputs/whipple_bicycle.mg"
grep -q '^Roll\[3\] = Dot( CF.GetVelocity(N), Ay> )' "$src" && grep -q '^Roll\[5\] = Dot( CF.GetVelocity(N), Ax> )' "$src" \
    || { echo "FAIL: inputs/whipple_bicycle.mg does not have the rows this test permutes"; exit 1; }
# E0: the energy's closed form at the upright start (tests/e2e/bicycle.sh)
E0=$(awk 'BEGIN { g = 9.81; v = 4.6; w = 0.5; m = 2 + 85 + 4 + 3
    printf "%.17g", 0.5*m*v*v + 0.5*(0.12/0.3^2 + 0.28/0.35^2)*v*v + 0.5*80.81722*w*w + g*(2*0.3 + 85*0.9 + 4*0.7 + 3*0.35) }')
build() {  # build NAME: mgc --no-build, then the C at -O1 (gcc -O2 of 120 KB takes most of the test)
    "$mgc" --no-build "$1.mg" || return 1
    ${CC:-cc} -O1 -std=c11 -D_DEFAULT_SOURCE -I"$top/runtime" -o "$1" "$1.c" "$top/build/libmgrt.a" \
        -lsundials_cvode -lsundials_nvecserial -lm
}
runs() {  # runs NAME: the 5 s run and the first row from lean 0.1, steer 0.2
    ./"$1" -q --no-plot --set E0="$E0" --set relError=1e-12 --set absError=1e-12 \
        || { echo "FAIL $1: the program failed"; fail=1; return; }
    r=$(awk -v E0="$E0" 'NR > 5 && NF { n++; if (n == 1) { d0 = $7; v0 = $4 }
            d = $7 - d0; if (d < 0) d = -d; if (d > dm) dm = d
            h = $6 < 0 ? -$6 : $6; if (h > hm) hm = h; tl = $1 }
        END { printf "%d rows to t = %g s: speed %s m/s at t = 0; drift %.2e relative; front contact height up to %.2e m", n, tl, v0, dm/E0, hm
              exit !(n == 501 && tl == 5 && v0 == 4.6 && dm/E0 < 1e-8 && hm < 1e-9) }' "$1.1")
    if [ $? -eq 0 ]; then echo "ok   $1: $r"; else echo "FAIL $1: $r (limits 1e-8, 1e-9 m)"; fail=1; fi
    ./"$1" -q --no-plot --out off --set phi=0.1 --set delta=0.2 --set tFinal=0.01 \
        || { echo "FAIL $1: the program from lean 0.1, steer 0.2 failed"; fail=1; return; }
    awk 'NR == 6 { print $1, $2, $3, $4, $5 }' "off/$1.1" > "$1.first"
}
with_drift() {  # with_drift FILE: the script with Drift = Energy - E0 as the last column
    sed -e 's/^Energy = KE + PE.*/&\nConstant       E0 = 0 J\nDrift = Energy - E0/' \
        -e 's/^\(Output  .*FrontHeight m\)$/\1, Drift J/' "$1"
}
first=""
for o in "Ay Az Ax" "Ax Ay Az" "Ax Az Ay" "Ay Ax Az" "Az Ax Ay" "Az Ay Ax"; do
    set -- $o
    n=rows_$1$2$3
    with_drift "$src" | sed -e "s/^\(Roll\[3\] = Dot( CF.GetVelocity(N), \)Ay>/\1$1>/" \
        -e "s/^\(Roll\[4\] = Dot( CF.GetVelocity(N), \)Az>/\1$2>/" -e "s/^\(Roll\[5\] = Dot( CF.GetVelocity(N), \)Ax>/\1$3>/" \
        -e "s/^\(ODE( Kane, .*)  *\)whipple_bicycle\$/\1$n/" > $n.mg
    grep -q "^ODE(.* $n\$" $n.mg && grep -q "^Output.*Drift J\$" $n.mg || { echo "FAIL: $n.mg was not made"; fail=1; continue; }
    build $n || { echo "FAIL: $n does not build"; fail=1; continue; }
    runs $n
    [ -n "$first" ] || first=$n
done
# the two-statement form, the front rows in the natural order
n=two_AxAyAz
with_drift "$src" | awk '
    /^Roll\[1\]/ { print "RearRoll[1] = Dot( CR.GetVelocity(N), Nx> )"; print "RearRoll[2] = Dot( CR.GetVelocity(N), Ny> )"
                   print "SolveDt( RearRoll, x'"'"', y'"'"' )"
                   print "FrontRoll[1] = Dot( CF.GetVelocity(N), Ax> )"; print "FrontRoll[2] = Dot( CF.GetVelocity(N), Ay> )"
                   print "FrontRoll[3] = Dot( CF.GetVelocity(N), Az> )"
                   print "SolveDt( FrontRoll, psi'"'"', thetaB'"'"', thetaF'"'"' );"; next }
    /^Roll\[/ || /^SolveDt\( Roll,/ { next }
    /^ODE\( Kane,/ { sub(/whipple_bicycle$/, "'$n'") }
    { print }' > $n.mg
grep -q "^SolveDt( FrontRoll, psi', thetaB', thetaF' );" $n.mg && grep -q "^ODE(.* $n\$" $n.mg || { echo "FAIL: $n.mg was not made"; exit 1; }
if build $n; then runs $n; else echo "FAIL: $n does not build"; fail=1; fi
# the first rows from lean 0.1, steer 0.2
for f in rows_*.first two_*.first; do
    [ -f "$f" ] || continue
    if cmp -s "$f" "$first.first"; then echo "ok   ${f%.first} from lean 0.1, steer 0.2: first row $(cat "$f")"
    else echo "FAIL ${f%.first} from lean 0.1, steer 0.2: first row $(cat "$f"), $first gives $(cat "$first.first")"; fail=1; fi
done
check "from lean 0.1, steer 0.2: Speed 4.601961 m/s, energy 1822.376 J" \
    awk '{ exit !($4 == "4.601961E+00" && $5 == "1.822376E+03") }' "$first.first"
exit $fail
