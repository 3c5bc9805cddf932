#!/bin/sh
# mgc --check: every Kane and Lagrange model of inputs/ (and the F = m a earthquake)
# agrees with the other methods to 1e-9; a script whose hand-written F = m a projection
# has a sign error in an applied force is reported (difference above 1e-3).
set -u
fail=0
for f in orbit_kane orbit_lagrange quake_fma quake_kane quake_lagrange spherical_pendulum \
         double_pendulum_kane double_pendulum_lagrange rolling_disk slider_crank; do
    out=$("$MGC" --check "$MGC_TOP/inputs/$f.mg") || { echo "FAIL: $f: mgc --check exit status"; fail=1; continue; }
    last=$(printf '%s\n' "$out" | tail -1)
    v=${last#max relative difference: }
    echo "$f: $last"
    awk -v v="$v" 'BEGIN { exit !(v + 0 < 1e-9) }' || { echo "FAIL: $f differs"; printf '%s\n' "$out"; fail=1; }
done
# the same earthquake, the column force added to the model but projected by hand with a sign error
sed -e "s|^Dynamics = Dot( Q.GetDynamics(), Nx> )|Dynamics = m*Dot( Q.GetAcceleration(N), Nx> ) + beq*x' - keq*x|" \
    "$MGC_TOP/inputs/quake_fma.mg" > wrong.mg
grep -q "keq\*x$" wrong.mg || { echo "FAIL: the wrong script was not made"; exit 1; }
out=$("$MGC" --check wrong.mg); last=$(printf '%s\n' "$out" | tail -1); v=${last#max relative difference: }
echo "wrong.mg: $last"
awk -v v="$v" 'BEGIN { exit !(v + 0 > 1e-3) }' || { echo "FAIL: the sign error was not reported"; fail=1; }
[ -e wrong.c ] && { echo "FAIL: --check wrote a C file"; fail=1; }
exit $fail
