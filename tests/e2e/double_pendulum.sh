#!/bin/sh
# A double pendulum of two uniform rods (inputs/double_pendulum_kane.mg and _lagrange.mg):
# energy conserved within 1e-8 of the largest kinetic energy over 20 s at relError 1e-12,
# absError 1e-14 (the script prints Drift = KE + PE - E0, E0 computed at the start), and the
# two methods give the same motion (their equations are compared at random states by
# test_three_ways; here the tables agree within 1e-6 deg for the first 2 s: the motion is
# chaotic, so rounding differences grow later).
set -u
fail=0
for v in kane lagrange; do
    cp "$MGC_TOP/inputs/double_pendulum_$v.mg" .
    "$MGC" "double_pendulum_$v.mg" && "./double_pendulum_$v" -q || { echo "FAIL: $v"; fail=1; continue; }
    tail -n +6 "double_pendulum_$v.1" | awk -v v="$v" '
        { d = $5 < 0 ? -$5 : $5; if (d > md) md = d; if ($4 > mk) mk = $4; n++ }
        END { printf "%s: %d rows, largest |E - E0| %.3e J, largest KE %.4f J, ratio %.2e (limit 1e-8)\n", v, n, md, mk, md / mk
              exit !(n == 2001 && md / mk < 1e-8) }' || fail=1
done
paste double_pendulum_kane.1 double_pendulum_lagrange.1 | tail -n +6 | awk '
    $1 <= 2 { for (i = 2; i <= 3; i++) { d = $i - $(i + 5); if (d < 0) d = -d; if (d > m) m = d } }
    END { printf "kane vs lagrange: largest angle difference over 0..2 s %.2e deg (limit 1e-6)\n", m; exit !(m < 1e-6) }' || fail=1
exit $fail
