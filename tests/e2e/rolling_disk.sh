#!/bin/sh
# A disk rolling without slip (inputs/rolling_disk.mg: heading, lean, spin; SolveDt for
# the no-slip constraint, Kane's method for the independent speeds):
# - started in steady turning (the spin that keeps a 20 deg lean at 1 rad/s of heading
#   rate, solved by mgc from Kane's lean equation), it stays on its circle within 1e-6 m
#   over 10 s and its lean does not change;
# - its energy stays within 1e-8 of its kinetic energy, and the velocity of the material
#   contact point (both horizontal components) within 1e-9 m/s, in that run and in a
#   perturbed one (q2' = 0.5 rad/s at the start), at relError 1e-12, absError 1e-14.
set -u
fail=0
cp "$MGC_TOP/inputs/rolling_disk.mg" .
"$MGC" rolling_disk.mg || { echo "FAIL: mgc"; exit 1; }
check() {
    tail -n +6 rolling_disk.1 | awk -v label="$1" -v circle="$2" '
        { d = $6 < 0 ? -$6 : $6; if (d > md) md = d; if ($5 > mk) mk = $5
          for (i = 7; i <= 8; i++) { s = $i < 0 ? -$i : $i; if (s > ms) ms = s }
          o = $9 < 0 ? -$9 : $9; if (o > mo) mo = o; if (NR == 1) q0 = $4; dq = $4 - q0; if (dq < 0) dq = -dq; if (dq > mq) mq = dq; n++ }
        END { printf "%s: %d rows, |E - E0|/max KE %.2e, slip %.2e m/s, off the circle %.2e m, lean change %.2e deg\n", label, n, md / mk, ms, mo, mq
              bad = !(n == 1001 && md / mk < 1e-8 && ms < 1e-9)
              if (circle) bad = bad || !(mo < 1e-6 && mq < 1e-6)
              exit bad }'
}
./rolling_disk -q && check "steady turning" 1 || { echo "FAIL: steady turning"; fail=1; }
./rolling_disk -q --set "q2'=0.5" && check "perturbed" 0 || { echo "FAIL: perturbed"; fail=1; }
exit $fail
