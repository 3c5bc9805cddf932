#!/bin/sh
# --method bdf on a stiff explicit system (inputs/stiff_spring.mg: time constants 1 ms and
# 0.1 s): the program gives CVODE the symbolic Jacobian (--stats says "analytic"), takes
# fewer than a twentieth of the steps of Adams, and matches the closed form
# x = (s2*e^(s1 t) - s1*e^(s2 t))*x0/(s2 - s1) within 1e-8 m at every print time.
set -u
fail=0
cp "$MGC_TOP/inputs/stiff_spring.mg" .
"$MGC" stiff_spring.mg || exit 1
./stiff_spring -q --method adams --stats 2> adams.txt || { echo "FAIL: adams"; fail=1; }
./stiff_spring -q --method bdf --stats 2> bdf.txt || { echo "FAIL: bdf"; fail=1; }
cat adams.txt bdf.txt
grep -q "(analytic)" bdf.txt || { echo "FAIL: bdf did not use the analytic Jacobian"; fail=1; }
sa=$(sed -n 's/.*steps \([0-9]*\),.*/\1/p' adams.txt); sb=$(sed -n 's/.*steps \([0-9]*\),.*/\1/p' bdf.txt)
[ "$sb" -lt $((sa / 20)) ] || { echo "FAIL: bdf took $sb steps, adams $sa"; fail=1; }
tail -n +6 stiff_spring.1 | awk '
    BEGIN { k = 1e4; b = 1e3; d = sqrt(b * b - 4 * k); s1 = (-b + d) / 2; s2 = (-b - d) / 2 }
    { t = $1; x = (s2 * exp(s1 * t) - s1 * exp(s2 * t)) * 0.1 / (s2 - s1); e = $2 - x; if (e < 0) e = -e; if (e > m) m = e }
    END { printf "bdf: largest error against the closed form %.2e m (limit 1e-8)\n", m; exit !(m < 1e-8) }' || fail=1
exit $fail
