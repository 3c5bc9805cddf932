#!/bin/sh
# A coefficient matrix that becomes singular: ODE( cos(t)*x'' + x, x'' ) is solved
# numerically at every step and cos(t) vanishes at t = pi/2.  The program exits 1 with
# "NAME: error at t = ...: singular coefficient matrix in ODE equations" and the state
# line, and NAME.1 keeps every row before the failure (each one finite).
set -u
cat > sing.mg <<'MG'
Variable x''
Input x = 1, x' = 0, tFinal = 3, tStep = 0.01
Output t, x, x''
ODE( cos(t)*x'' + x, x'' ) sing
MG
"$MGC" --units=off sing.mg || { echo "FAIL: mgc"; exit 1; }
./sing -q 2> err.txt; rc=$?
cat err.txt
[ $rc -ne 0 ] || { echo "FAIL: exit status 0"; exit 1; }
grep -q "^sing: error at t = .*: singular coefficient matrix in ODE equations$" err.txt || { echo "FAIL: message"; exit 1; }
grep -q "^sing: state: x = .*, x' = " err.txt || { echo "FAIL: state line"; exit 1; }
tail -n +6 sing.1 | awk '
    { for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9]\.[0-9]+E[-+][0-9]+$/) bad = 1; last = $1; n++ }
    END { printf "%d rows kept, the last at t = %s (pi/2 = 1.5708)\n", n, last; exit bad || n < 150 || last + 0 > 1.5708 }'
