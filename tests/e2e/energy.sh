#!/bin/sh
# A conservative particle system (inputs/spherical_pendulum.mg, Kane's method) keeps its
# energy: over 20 s at relError 1e-12, absError 1e-14, (E - E0) stays within 1e-8 of the
# largest kinetic energy.  The script prints Drift = (E - E0)/E0, with E0 computed when
# the program starts (Input E0 = EvaluateToNumber(Energy)).
set -u
cp "$MGC_TOP/inputs/spherical_pendulum.mg" .
"$MGC" spherical_pendulum.mg && ./spherical_pendulum -q || { echo "FAIL: build or run"; exit 1; }
tail -n +6 spherical_pendulum.1 | awk '
    { d = $6 < 0 ? -$6 : $6; e = $5 < 0 ? -$5 : $5; if (d * e > md) md = d * e; if ($4 > mk) mk = $4; n++ }
    END { r = md / mk; printf "%d rows; largest |E - E0| = %.3e J, largest KE = %.4f J, ratio %.2e (limit 1e-8)\n", n, md, mk, r
          exit !(n == 2001 && r < 1e-8) }'
