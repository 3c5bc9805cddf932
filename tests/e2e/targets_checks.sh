#!/bin/sh
# tier: slow
# tests/e2e/targets_checks.sh - NAME.m (GNU Octave) and NAME.py (/usr/bin/python3) beyond the
# tables of targets.sh (language.md 10.6):
#   the acceptance values of inputs/orbit.mg (acceptance-orbit.md 1.5) in both;
#   overrides: the orbit with m = 300 kg ('m', 300 in Octave; --set m=300 kg and --set "m=3E5 g"
#     in Python) has H 1.5 times the script's, every row within 1e-6, as --set does in C;
#   the double pendulum by Kane with ODE(eqs, unknowns): the linear solve in each, energy
#     drift below 1e-7 J;
#   a constant without a value: both refuse to start (status 2), name it, and write no table;
#   the run limit: --max-rows / 'maxRows' refuse a run of too many rows with the message of 10.5;
#   a run-time failure (a singular matrix) reports t and the state, keeps the rows written.
set -u
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/targets.sh"
oct() {  # oct DIR EXPR: run EXPR in GNU Octave in DIR; its status is what EXPR returns
    (cd "$1" && octave --no-gui --norc --eval "exit($2)" >out 2>err)
}
# values TABLE SCALE: checks of acceptance-orbit.md 1.5 on orbit.2 (H scaled by SCALE)
values() {
    awk -v scale="$2" '
    function abs(x) { return x < 0 ? -x : x }
    FNR > 5 && NF > 0 { n++; for (j = 1; j <= NF; j++) r[n, j - 1] = $j + 0 }
    END {
        H = 2.955139e13 * scale; bad = ""
        if (n != 241) bad = bad "; " n " rows, not 241"
        dh = dk = 0; im = 1
        for (i = 1; i <= n; i++) {
            if (abs(r[i, 5] - H) / H > dh) dh = abs(r[i, 5] - H) / H
            if (abs(r[i, 6] + 6.600142e8) / 6.600142e8 > dk) dk = abs(r[i, 6] + 6.600142e8) / 6.600142e8
            if (r[i, 2] > r[im, 2]) im = i
        }
        if (dh > 1e-6) bad = bad sprintf("; H off by %.2e relative", dh)
        if (dk > 1e-6 && scale == 1) bad = bad sprintf("; KePe off by %.2e relative", dk)
        if (abs(r[im, 2] - 78554.66) > 1 || abs(r[im, 0] - 20.4) > 1e-9) bad = bad sprintf("; r_max %.2f km at %.1f h", r[im, 2], r[im, 0])
        for (i = 1; i < n && !c; i++)
            if (r[i, 1] < 360 && 360 <= r[i + 1, 1]) c = i
        if (!c || abs(r[c, 0] - 40.8) > 1e-9 || abs(r[c, 1] - 356.784) > 0.01 || abs(r[c + 1, 1] - 360.221) > 0.01)
            bad = bad (c ? sprintf("; theta crosses 360 deg at %.1f h (%.3f to %.3f)", r[c, 0], r[c, 1], r[c + 1, 1]) : "; theta does not cross 360 deg")
        if (bad != "") { print "FAIL " substr(bad, 3); exit 1 }
        printf "H within %.1e, KePe within %.1e, r_max %.2f km at %.1f h, period between %.1f and %.1f h\n", dh, dk, r[im, 2], r[im, 0], r[c, 0], r[c + 1, 0]
    }' "$1"
}

# ---- the orbit: acceptance values, and m = 300 kg ----
mkdir -p orbit/m orbit/py orbit/m300 orbit/py300 orbit/pyg && cd orbit || exit 1
"$mgc" -o orbit.m "$top/inputs/orbit.mg" && "$mgc" -o orbit.py "$top/inputs/orbit.mg" || { echo "FAIL mgc -o"; exit 1; }
for d in m m300; do cp orbit.m $d/; done
for d in py py300 pyg; do cp orbit.py $d/; done
oct m "orbit('quiet', true, 'plot', false)"; check "Octave: orbit() exits 0" test $? -eq 0
r=$(values m/orbit.2 1); check "Octave: $r" test $? -eq 0
(cd py && $py orbit.py -q --no-plot); check "Python: python3 orbit.py exits 0" test $? -eq 0
r=$(values py/orbit.2 1); check "Python: $r" test $? -eq 0
oct m300 "orbit('m', 300, 'quiet', true, 'plot', false)"
r=$(values m300/orbit.2 1.5); check "Octave, 'm', 300: $r" test $? -eq 0
(cd py300 && $py orbit.py -q --no-plot --set m=300 kg)
r=$(values py300/orbit.2 1.5); check "Python, --set m=300 kg: $r" test $? -eq 0
(cd pyg && $py orbit.py -q --no-plot --set "m=3E5 g")
check "Python, --set \"m=3E5 g\" writes the table of --set m=300 kg" cmp -s pyg/orbit.2 py300/orbit.2
(cd py && $py orbit.py --set m=3 s >/dev/null 2>err); rc=$?
check "Python, --set m=3 s: status 2 (got $rc) and the unit error" \
    sh -c "test $rc -eq 2 && grep -q \"unit 's' does not match the dimension of 'm' (kg)\" py/err"
(cd py && $py orbit.py --set tStep=1e-9 >/dev/null 2>err); rc=$?
check "Python, --set tStep=1e-9: status 2 (got $rc) and the run limit of 10.5" \
    sh -c "test $rc -eq 2 && grep -qx 'orbit: error: tFinal and tStep give 1.728000E+14 rows; the limit is 10000000 (raise it with --max-rows N)' py/err"
oct m "orbit('tStep', 1, 'maxRows', 1000, 'quiet', true)"; rc=$?
check "Octave, 'maxRows', 1000: status 2 (got $rc) and the run limit" \
    sh -c "test $rc -eq 2 && grep -q 'orbit: error: tFinal and tStep give 1.728010E+05 rows; the limit is 1000' m/err"
(cd py && $py -c "import orbit; print(orbit.rhs(0.0, orbit.y0, orbit.c0))" >imp 2>&1)
check "Python: import orbit; rhs(0, y0, c0) = [0, theta', r*theta'^2 - G*mE/r^2, 0] ($(cat py/imp))" \
    awk '{ gsub(/[][ ]/, ""); n = split($0, v, ","); r = 42108000.0; w = 0.3 / 3600; d1 = v[2] - w; d2 = v[3] - (r * w * w - 6.67e-11 * 5.97e24 / r ^ 2)
           exit !(NR == 1 && n == 4 && v[1] == 0 && d1 < 1e-18 && -d1 < 1e-18 && d2 < 1e-12 && -d2 < 1e-12 && v[4] == 0) }' py/imp
cd ..

# ---- the double pendulum by Kane: ODE(eqs, unknowns) ----
# inputs/double_pendulum_kane.mg with ODE( Kane, qA'', qB'' ) instead of its Solve
mkdir -p dp/m dp/py && cd dp || exit 1
sed -e "/^Solve( Kane/d" -e "s/^ODE()  double_pendulum_kane/ODE( Kane, qA'', qB'' ) dp/" "$top/inputs/double_pendulum_kane.mg" >dp.mg
grep -q "^ODE( Kane, qA'', qB'' ) dp" dp.mg || { echo "FAIL: dp.mg"; exit 1; }
"$mgc" -o dp.m dp.mg && "$mgc" -o dp.py dp.mg || { echo "FAIL mgc -o dp"; exit 1; }
check "dp.m solves A x = b with \\ (mdlSolve)" grep -q 'mg_x = mg_A \\ mg_b;' dp.m
check "dp.py solves A x = b (model_solve, np.linalg.solve)" grep -q 'mg_x = np.linalg.solve(mg_A, mg_b)' dp.py
cp dp.m m/ && cp dp.py py/
oct m "dp('quiet', true, 'plot', false)"; check "Octave: dp() exits 0" test $? -eq 0
(cd py && $py dp.py -q --no-plot); check "Python: dp.py exits 0" test $? -eq 0
for t in m py; do
    r=$(awk 'FNR > 5 && NF > 0 { n++; d = $5 < 0 ? -$5 : $5; if (d > dmax) dmax = d; if (n == 1 || $4 > ke) ke = $4 }
             END { printf "%d rows, largest |Drift| %.1e J, largest KE %.3f J\n", n, dmax, ke; exit !(n == 2001 && dmax < 1e-7) }' $t/dp.1)
    check "$t: double pendulum, $r" test $? -eq 0
done
cd ..

# ---- a constant without a value; a singular matrix at run time ----
mkdir -p miss/m miss/py && cd miss || exit 1
cat > spring.mg <<'MG'
Constant k, m = 2 kg
Variable x''
x'' = -k*x/m
Input x = 0.1 m, x' = 0 m/s, tFinal = 1 s, tStep = 0.1 s
Output t s, x m
ODE() spring
MG
"$mgc" -o spring.m spring.mg 2>/dev/null && "$mgc" -o spring.py spring.mg 2>/dev/null || { echo "FAIL mgc -o spring"; exit 1; }
cp spring.m m/ && cp spring.py py/
oct m "spring('quiet', true)"; rc=$?
check "Octave: a missing k gives status 2 (got $rc), names k, writes no table" \
    sh -c "test $rc -eq 2 && grep -q 'spring: error: no value for k (unknown unit)' m/err && test ! -e m/spring.1"
(cd py && $py spring.py -q >out 2>err); rc=$?
check "Python: a missing k gives status 2 (got $rc), names k, writes no table" \
    sh -c "test $rc -eq 2 && grep -qx 'spring: error: no value for k (unknown unit); give each with --set NAME=VALUE \[unit\]' py/err && test ! -e py/spring.1"
(cd py && $py spring.py -q --set k=8 N/m); check "Python: --set k=8 N/m runs" test $? -eq 0
r=$(awk 'FNR > 5 && NF > 0 { e = $2 - 0.1 * cos(2 * $1); if (e < 0) e = -e; if (e > d) d = e }
         END { printf "x within %.1e m of 0.1 cos(2t)\n", d; exit (d > 1e-7) }' py/spring.1)
check "Python, k = 8 N/m: $r" test $? -eq 0
cat > sing.mg <<'MG'
Variable x''
Input x = 1, x' = 0, tFinal = 2, tStep = 0.1
Output t, x
Eq[1] = (1 - t)*x'' + x
ODE( Eq, x'' ) sing
MG
"$mgc" -o sing.m --units=off sing.mg 2>/dev/null && "$mgc" -o sing.py --units=off sing.mg 2>/dev/null || { echo "FAIL mgc -o sing"; exit 1; }
cp sing.m m/ && cp sing.py py/
(cd py && $py sing.py -q >out 2>err); rc=$?
check "Python: a singular matrix at t = 1 gives status 1 (got $rc), the reason, t and the state, and keeps the rows" \
    sh -c "test $rc -eq 1 && grep -q '^sing: error at t = .*singular coefficient matrix' py/err && grep -q '^sing: state: x = ' py/err && test \$(tail -n +6 py/sing.1 | wc -l) -ge 10"
oct m "sing('quiet', true)"; rc=$?
check "Octave: the same (status $rc)" \
    sh -c "test $rc -eq 1 && grep -q '^sing: error at t = .*singular coefficient matrix' m/err && grep -q '^sing: state: x = ' m/err && test \$(tail -n +6 m/sing.1 | wc -l) -ge 10"
cat py/err m/err | grep "^sing"
cd ..
exit $fail
