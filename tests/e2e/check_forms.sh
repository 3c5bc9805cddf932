#!/bin/sh
# Issue 14, point 10: mgc --check compares every Solve or ODE(eqs, unknowns) that defines the
# motion with independent derivations, whatever form the script's equations take:
#   * Solve(Kane, uA', uB') with generalized speeds other than q' (tests/corpus/double_pendulum_rods.mg):
#     not against Kane's method (the script's equations are Kane's), against Gibbs-Appell's and
#     Lagrange's (through the kinematical equations qA' = uA, qB' = uB - uA); a wrong term is seen by both;
#   * Solve(Eq, r'', Fn1, Fn2) with algebraic unknowns (tests/corpus/bead_tube.mg): Kane, Gibbs-Appell
#     and Lagrange;
#   * ODE(Dynamics, 20 unknowns) by F = m a, ten pucks joined by springs and dampers: all three;
# each to 1e-12, in the exact line format; a wrong equation in the 20-unknown model is found
# (difference above 1e-3); and the `none (REASON)` line when no method applies.
set -u
fail=0
pat='^check: [A-Za-z'"'"' ()-]+ and the script'"'"'s equations: max relative difference [0-9.]+e[-+][0-9]+ over [0-9]+ random states$'
run() {     # FILE, the number of comparisons wanted
    out=$("$MGC" --check "$1" 2> err.txt); rc=$?
    [ $rc -eq 0 ] || { echo "FAIL: $1: exit status $rc"; cat err.txt; fail=1; return; }
    printf '%s\n' "$out"
    n=$(printf '%s\n' "$out" | grep -Ec "$pat")
    [ "$n" -eq "$2" ] || { echo "FAIL: $1: $n comparisons, wanted $2"; fail=1; }
    last=$(printf '%s\n' "$out" | tail -1)
    v=${last#max relative difference: }
    awk -v v="$v" 'BEGIN { exit !(v ~ /^[0-9.]+e[-+][0-9]+$/ && v + 0 < 1e-12) }' ||
        { echo "FAIL: $1: $last"; fail=1; }
    for m in $(printf '%s\n' "$out" | grep -E "$pat" | sed 's/.*difference \([^ ]*\) over.*/\1/'); do
        awk -v v="$m" 'BEGIN { exit !(v + 0 < 1e-12) }' || { echo "FAIL: $1: a comparison gives $m"; fail=1; }
    done
    [ -e "${1%.mg}.c" ] && { echo "FAIL: --check wrote a C file"; fail=1; }
}
cp "$MGC_TOP/tests/corpus/double_pendulum_rods.mg" "$MGC_TOP/tests/corpus/bead_tube.mg" .
run double_pendulum_rods.mg 2
printf '%s\n' "$out" | grep -q "^check: Lagrange's method (through the speeds' kinematical equations) and the script's equations: " ||
    { echo "FAIL: no Lagrange comparison through qA' = uA, qB' = uB - uA"; fail=1; }
# the same with a wrong term in Kane[1]: both methods see it
sed "s/^Solve( Kane, uA', uB' )/Kane[1] := Kane[1] + 0.1*uA\n&/" double_pendulum_rods.mg > wrong_rods.mg
grep -q '^Kane\[1\] := Kane\[1\] + 0.1\*uA$' wrong_rods.mg || { echo "FAIL: wrong_rods.mg not made"; fail=1; }
out=$("$MGC" --check --units=off wrong_rods.mg 2>/dev/null)
printf '%s\n' "$out"
n=$(printf '%s\n' "$out" | grep -E "$pat" | awk '{ v = $0; sub(/.*difference /, "", v); sub(/ over.*/, "", v); if (v + 0 > 1e-3) n++ } END { print n + 0 }')
[ "$n" -eq 2 ] || { echo "FAIL: the wrong term in Kane[1] was seen by $n methods, not 2"; fail=1; }
printf '%s\n' "$out" | grep -qxF "check: Kane's method does not apply: the script's equations come from it" ||
    { echo "FAIL: Kane's equations compared with Kane's method"; fail=1; }
printf '%s\n' "$out" | grep -q "^check: Gibbs-Appell's method and the script's equations: " ||
    { echo "FAIL: no Gibbs-Appell comparison"; fail=1; }
run bead_tube.mg 3
# 20 unknowns: ten pucks in a plane, F = m a projected on Nx> and Ny>
{
    echo "NewtonianFrame N"
    echo "Constant k = 40 N/m, c = 0.3 N*s/m, Ln = 0.5 m, F0 = 2 N, W = 1 rad/s"
    for i in 1 2 3 4 5 6 7 8 9 10; do
        echo "Particle P$i"; echo "Variable x$i'', y$i''"; echo "P$i.SetMass( m$i = 0.$i kg )"
        echo "P$i.Translate( No, x$i*Nx> + y$i*Ny> )"
    done
    prev=No
    for i in 1 2 3 4 5 6 7 8 9 10; do
        echo "P$i.AddForceSpring( $prev, k, Ln )"; echo "P$i.AddForceDamper( $prev, c )"; prev=P$i
    done
    echo "P10.AddForce( F0*sin(W*t)*Nx> )"
    n=0; u=""
    for i in 1 2 3 4 5 6 7 8 9 10; do
        n=$((n+1)); echo "Dynamics[$n] = Dot( P$i.GetDynamics(), Nx> )"
        n=$((n+1)); echo "Dynamics[$n] = Dot( P$i.GetDynamics(), Ny> )"
        u="$u, x$i'', y$i''"
    done
    for i in 1 2 3 4 5 6 7 8 9 10; do echo "Input x$i = 0.$i m, y$i = 0.$((i * 5 % 10)) m, x$i' = 0 m/s, y$i' = 0 m/s"; done
    echo "Input tFinal = 1 s"
    echo "ODE( Dynamics$u ) chain20"
} > chain20.mg
run chain20.mg 3
printf '%s\n' "$out" | grep -q "over 3 random states$" || { echo "FAIL: chain20: not 3 states"; fail=1; }
sed 's/^Dynamics\[1\] = Dot( P1.GetDynamics(), Nx> )$/& + 0.1*x1'"'"'/' chain20.mg > wrong20.mg
grep -q "Nx> ) + 0.1\*x1'$" wrong20.mg || { echo "FAIL: wrong20.mg not made"; fail=1; }
out=$("$MGC" --check wrong20.mg 2>/dev/null); last=$(printf '%s\n' "$out" | tail -1); v=${last#max relative difference: }
echo "wrong20.mg: $last"
awk -v v="$v" 'BEGIN { exit !(v + 0 > 1e-3) }' || { echo "FAIL: the wrong equation was not found"; fail=1; }
# a Solve of kinematical equations (Solve(Kin, qA', qB', qD'), no mass in them) is not the motion:
# only the ODE(Dynamics, wx', wy', wz') of tests/scripts/rolling_disk_wxyz.mg is compared
if [ -f "$MGC_TOP/tests/scripts/rolling_disk_wxyz.mg" ]; then
    out=$("$MGC" --check "$MGC_TOP/tests/scripts/rolling_disk_wxyz.mg" 2>/dev/null)
    printf '%s\n' "$out"
    [ "$(printf '%s\n' "$out" | grep -c "^check: Kane's method")" -eq 1 ] || { echo "FAIL: the kinematical Solve was compared"; fail=1; }
fi
# none applies: equations without mechanics, and a file without a Solve of the motion
cat > plain.mg <<'MG'
Variable x''
Constant k = 4 1/s^2
Solve( x'' + k*x, x'' )
Input x = 1, x' = 0, tFinal = 1 s
MG
out=$("$MGC" --check plain.mg); rc=$?
[ $rc -eq 0 ] || { echo "FAIL: plain.mg exit status $rc"; fail=1; }
[ "$(printf '%s\n' "$out" | tail -1)" = "max relative difference: none (no NewtonianFrame: the script's equations are the only derivation)" ] ||
    { echo "FAIL: plain.mg: $out"; fail=1; }
printf 'Constant a = 2\nb = a^2\n' > nomotion.mg
out=$("$MGC" --check nomotion.mg); rc=$?
[ $rc -eq 0 ] && [ "$out" = "max relative difference: none (no Solve or ODE(eqs, unknowns) defines the motion)" ] ||
    { echo "FAIL: nomotion.mg: $rc $out"; fail=1; }
# --check writes no files, not even the transcript of a Save
printf 'Constant a = 2\nb = a^2\nSave saved.all\n' > save.mg
"$MGC" --check save.mg > /dev/null 2>&1 || { echo "FAIL: save.mg"; fail=1; }
[ -e saved.all ] && { echo "FAIL: --check wrote saved.all"; fail=1; }
printf 'Variable x\ny = q\n' > bad.mg
"$MGC" --check bad.mg > /dev/null 2>&1; rc=$?
[ $rc -eq 1 ] || { echo "FAIL: a script error gives exit status $rc with --check"; fail=1; }
exit $fail
