#!/bin/sh
# A closed loop (inputs/slider_crank.mg): crank, connecting rod and slider, the loop closed
# at the velocity level (SolveDt of the time derivative of the loop equations) with all
# three coordinates integrated.  The position-level loop residual stays below 1e-7 of the
# shortest link (La = 0.1 m) over 10 s.
set -u
cp "$MGC_TOP/inputs/slider_crank.mg" .
"$MGC" slider_crank.mg && ./slider_crank -q || { echo "FAIL: build or run"; exit 1; }
tail -n +6 slider_crank.1 | awk '
    { for (i = 5; i <= 6; i++) { s = $i < 0 ? -$i : $i; if (s > m) m = s } n++; if ($2 < q1min) q1min = $2 }
    END { printf "%d rows, largest loop residual %.2e m = %.2e of the shortest link (limit 1e-7); the crank turned to %.0f deg\n", n, m, m / 0.1, q1min
          exit !(n == 1001 && m / 0.1 < 1e-7) }'
