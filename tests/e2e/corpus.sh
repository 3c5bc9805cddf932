#!/bin/sh
# tests/corpus/: the eight course problems of issue 14 (see tests/corpus/README.md). Each is built
# and run, its columns are checked against closed forms or conservation laws with the tolerances
# below, and `mgc --check` must report at least one independent comparison below 1e-12.
set -u
fail=0
cp "$MGC_TOP"/tests/corpus/*.mg .
# colmax FILE COLUMN: the largest |value| in a column of a table
colmax() { awk -v c="$2" '$1 ~ /^[-0-9.]/ { v = $c < 0 ? -$c : $c; if (v > m) m = v } END { printf "%.3e\n", m }' "$1"; }
below() {   # FILE COLUMN LIMIT WHAT
    m=$(colmax "$1" "$2")
    echo "$1 $4: max |$m|"
    awk -v m="$m" -v l="$3" 'BEGIN { exit !(m + 0 <= l + 0) }' || { echo "FAIL: $1: $4 is $m, above $3"; fail=1; }
}
for f in driven_smd pendulum_ft_lbm bead_tube double_pendulum_rods heavy_top disk_incline two_pucks tilted_disk; do
    "$MGC" $f.mg 2> err.txt || { echo "FAIL: mgc $f.mg"; cat err.txt; fail=1; continue; }
    [ -s err.txt ] && { echo "FAIL: $f.mg has diagnostics"; cat err.txt; fail=1; }
    ./$f -q > /dev/null 2>&1 || { echo "FAIL: ./$f"; fail=1; continue; }
    out=$("$MGC" --check $f.mg 2>/dev/null) || { echo "FAIL: mgc --check $f.mg"; fail=1; }
    n=$(printf '%s\n' "$out" | grep -c "^check: .* and the script's equations: max relative difference ")
    last=$(printf '%s\n' "$out" | tail -1); v=${last#max relative difference: }
    echo "$f --check: $n comparisons, $last"
    [ "$n" -ge 1 ] && awk -v v="$v" 'BEGIN { exit !(v + 0 < 1e-12 && v ~ /e/) }' || { echo "FAIL: $f --check"; printf '%s\n' "$out"; fail=1; }
done
# 1. driven spring-mass-damper: s - Sc (column 4)
below driven_smd.1 4 1e-8 "s - closed form (m)"
# 2. pendulum in ft and lbm: energy drift (column 5), and the half period: the first time phi'
#    (column 3) goes from negative to positive, against pi*sqrt(L/g)/AGM(1, cos(30 deg))
below pendulum_ft_lbm.1 5 1e-8 "energy drift (ft*lbf)"
awk '$1 ~ /^[0-9.]/ { t = $1 + 0; w = $3 + 0
        if (have && pw < 0 && w >= 0 && t > 0.01) { half = pt + (t - pt) * (-pw) / (w - pw); exit }
        pt = t; pw = w; have = 1 }
     END { a = 1; b = cos(30 * 3.14159265358979 / 180)
           for (i = 0; i < 30; i++) { an = (a + b) / 2; b = sqrt(a * b); a = an }
           exact = 3.14159265358979 * sqrt(2.5 / 32.174) / a
           d = (half - exact) / exact; if (d < 0) d = -d
           printf "pendulum_ft_lbm half period %.9f s, exact %.9f s, relative difference %.2e\n", half, exact, d
           exit !(d < 1e-6) }' pendulum_ft_lbm.1 || { echo "FAIL: the pendulum's half period"; fail=1; }
# 3. bead in a spinning tube: ErrR, ErrV (GetVelocity(B)), ErrA (GetAcceleration(B)), the By> part
#    of a_Q_B (exactly 0), the two contact forces
below bead_tube.1 3 1e-7 "r - closed form (m)"
below bead_tube.1 4 1e-6 "Dot(v_Q_B>, Bx>) - closed form (m/s)"
below bead_tube.1 5 1e-6 "Dot(a_Q_B>, Bx>) - closed form (m/s^2)"
below bead_tube.1 6 0 "Dot(a_Q_B>, By>) (m/s^2)"
below bead_tube.1 7 1e-7 "Fn1 - 2*m*w*r' (N)"
below bead_tube.1 8 1e-12 "Fn2 - m*g (N)"
# 4. double pendulum of rods, speeds uA, uB: energy drift (column 5)
below double_pendulum_rods.1 5 1e-8 "energy drift (J)"
# 5. heavy top: energy drift, Hz and Ha
below heavy_top.1 5 1e-9 "energy drift (J)"
below heavy_top.1 6 1e-11 "change of Hz (kg*m^2/s)"
below heavy_top.1 7 1e-11 "change of Ha (kg*m^2/s)"
# 6. rolling disk: x, friction force, energy drift
below disk_incline.1 3 1e-9 "x - closed form (m)"
below disk_incline.1 4 1e-9 "friction force - closed form (N)"
below disk_incline.1 5 1e-9 "energy drift (J)"
# 7. two pucks: GetPower - dKE/dt on the run, the mass centre
below two_pucks.1 3 1e-9 "GetPower - dKE/dt (W)"
below two_pucks.1 4 1e-9 "x of the mass centre - closed form (m)"
below two_pucks.1 5 1e-9 "y of the mass centre - closed form (m)"
m=$(colmax two_pucks.1 2); awk -v m="$m" 'BEGIN { exit !(m > 1) }' || { echo "FAIL: GetPower is only $m W"; fail=1; }
# ... and at random states, with the push and without it (the spring and damper alone)
for F0 in 3 0; do
    sed -e "s/F0 = 3 N/F0 = $F0 N/" -e '/^Constant       X0/,$d' two_pucks.mg > pr.mg
    for s in 1 2 3; do
        vals=$(awk -v s=$s 'BEGIN { srand(s); printf "x1 = %.4f, y1 = %.4f, x2 = %.4f, y2 = %.4f, x1'"'"' = %.4f, y1'"'"' = %.4f, x2'"'"' = %.4f, y2'"'"' = %.4f", rand(), rand(), 1 + rand(), rand(), rand() - 0.5, rand() - 0.5, rand() - 0.5, rand() - 0.5 }')
        vals="$vals, k = 40, c = 0.8, Ln = 0.5, F0 = $F0, m1 = 1, m2 = 2"
        echo "Echo( Evaluate( Explicit(Power), $vals ), Evaluate( Explicit(Dt(KE)), $vals ) )" >> pr.mg
    done
    "$MGC" --echo pr.mg > pr.txt 2> err.txt || { echo "FAIL: pr.mg"; cat err.txt; fail=1; }
    grep -F -- '-> (' pr.txt | grep -F 'Evaluate(' | sed 's/.* = //' | awk -v F0=$F0 '
        { v[NR] = $1 + 0 }
        END { bad = NR != 6
              for (i = 1; i < NR; i += 2) { d = v[i] - v[i + 1]; if (d < 0) d = -d; s = v[i] < 0 ? -v[i] : v[i]
                  printf "F0 = %s N: GetPower %.7g W, dKE/dt %.7g W\n", F0, v[i], v[i + 1]
                  if (d > 1e-6 * (s + 1) || s < 1e-3) bad = 1 }
              exit bad }' || { echo "FAIL: GetPower and dKE/dt at random states (F0 = $F0)"; fail=1; }
done
# 8. tilted disk: the spin, the two bearing moments
below tilted_disk.1 4 1e-8 "q' - closed form (rad/s)"
below tilted_disk.1 5 1e-9 "Mx - closed form (N*m)"
below tilted_disk.1 6 1e-9 "My - closed form (N*m)"
exit $fail
