#!/bin/sh
# Problems 12.2 and 12.3 (inputs/particle_12_2.mg, particle_12_3.mg):
# - 12.3: Q (1 kg) moving clockwise at 12 m/s on a circle of radius 4 m about No, and
#   P moving toward +Nx> at 12 m/s on the line y = 4 m: both angular momenta about No
#   are -48*Nz> kg*m^2/s (non-zero).
# - 12.2: K and L exist for a particle, a set of particles and System; they are refused
#   with a clear error for a point, a frame and a vector.
set -u
fail=0
cp "$MGC_TOP/inputs/particle_12_3.mg" "$MGC_TOP/inputs/particle_12_2.mg" .
out=$("$MGC" --echo particle_12_3.mg) || { echo "FAIL: 12.3 exit status"; fail=1; }
for v in HQz HPz; do
    line=$(printf '%s\n' "$out" | grep -- "-> ([0-9]*) $v = ")
    val=${line##* = }
    echo "12.3: $v = $val"
    awk -v x="$val" 'BEGIN { exit !(x + 48 < 1e-9 && x + 48 > -1e-9) }' || { echo "FAIL: $v is $val, not -48"; fail=1; }
done
printf '%s\n' "$out" | grep -q -- "-> ([0-9]*) HP> = -m\*R\*speed\*Nz>" || { echo "FAIL: HP> is not -48*m*Nz>"; fail=1; }
out=$("$MGC" --echo particle_12_2.mg) || { echo "FAIL: 12.2 exit status"; fail=1; }
for v in K1 L1 KS LS K L; do
    printf '%s\n' "$out" | grep -q -- "-> ([0-9]*) $v>* = " || { echo "FAIL: 12.2 has no response for $v"; fail=1; }
done
printf '%s\n' "$out" | grep -q -- "-> ([0-9]*) KS = m1\*x'^2/2 + m2\*(x'^2+y'^2)/2" || { echo "FAIL: KS"; fail=1; }
cat > refuse.mg <<'MG'
NewtonianFrame N
Point Tip( N )
RigidFrame R
K = Tip.GetKineticEnergy()
L> = R.GetLinearMomentum()
H> = Nx>.GetKineticEnergy()
M = System( Tip ).GetMass()
MG
"$MGC" refuse.mg 2> err.txt; rc=$?
[ $rc -eq 1 ] || { echo "FAIL: refuse.mg exit $rc"; fail=1; }
cat > want.txt <<'TXT'
refuse.mg:4:5: error: 'Tip' is a point; it has no mass, so no kinetic energy
refuse.mg:5:6: error: 'R' is a frame; it has no mass, so no linear momentum
refuse.mg:6:6: error: 'Nx>' is a vector; it has no mass, so no kinetic energy
refuse.mg:7:13: error: 'Tip' is a point; it has no mass
TXT
grep -E '^refuse.mg:[0-9]+:[0-9]+: ' err.txt > got.txt
cmp -s want.txt got.txt || { echo "FAIL: refusals"; diff want.txt got.txt; fail=1; }
[ $fail -eq 0 ] && echo "12.2 and 12.3: ok"
exit $fail
