#!/bin/sh
# tests/e2e/bicycle_linear.sh - the linear analysis of inputs/whipple_bicycle.mg (issue 24),
# against the benchmark of Meijaard, Papadopoulos, Ruina and Schwab (2007) as
# tests/data/bicycle_reference.dat holds it (the published matrices, and the eigenvalues of their
# state matrix computed once with numpy, tests/data/bicycle_reference.py):
#  1. its Linearize of Kane's equations about the upright straight run gives the benchmark's M,
#     C1, K0 and K2: each entry within 1e-12 relative of the published one, the paper's zeros
#     exactly 0 or below 1e-14 in magnitude.  The script is run by mgc --echo --no-build with a
#     line per entry added, EvaluateToNumber(M[i,j])/published - 1 (or the entry itself where the
#     paper has 0), so that the figures do not depend on the digits a response prints;
#  2. its GetEigen of the state matrix at v = 0, 2, 5 and 8 m/s (Eig0 ... Eig8, printed with
#     SetDigits(15)): every eigenvalue within 1e-10 1/s of the reference, in the same order;
#  3. at 4.2923 and 4.2924 m/s (Weave1, Weave2) and at 6.0242 and 6.0243 m/s (Capsize1,
#     Capsize2) the largest real part changes sign as the weave (4.292382536341 m/s) and capsize
#     (6.024262015388 m/s) speeds say: positive, negative, negative, positive, each within 1e-10
#     of the reference.
set -u
. "$(dirname "$0")/lib/common.sh"
ref="$top/tests/data/bicycle_reference.dat"
cp "$top/inputs/whipple_bicycle.mg" bike.mg
grep -q '^K2 = ' bike.mg || { echo "FAIL: inputs/whipple_bicycle.mg has no linear analysis (K2 = ...)"; exit 1; }
# the checks go before the Input statements (a statement after the ODE one is refused)
awk -v ref="$ref" '
BEGIN {
    while ((getline l < ref) > 0) {
        n = split(l, f, " ")
        if (f[1] == "M" || f[1] == "C1" || f[1] == "K0" || f[1] == "K2")
            for (k = 2; k <= 5; k++) { i = int((k - 2) / 2) + 1; j = (k - 2) % 2 + 1
                v = f[k] + 0
                if (v == 0) chk = chk sprintf("z%s%d%d = EvaluateToNumber( %s[%d,%d] )\n", f[1], i, j, f[1], i, j)
                else chk = chk sprintf("r%s%d%d = EvaluateToNumber( %s[%d,%d] )/(%s) - 1\n", f[1], i, j, f[1], i, j, f[k]) }
    }
}
/^Input / && !done { printf "%s", chk; done = 1 }
{ print }' bike.mg > bike2.mg
n=$(grep -c '^[rz]\(M\|C1\|K0\|K2\)[12][12] = ' bike2.mg)
check "16 entries to compare ($n)" test "$n" -eq 16
"$mgc" --echo --no-build bike2.mg > echo.txt 2> err.txt || { echo "FAIL: mgc bike2.mg"; cat err.txt; exit 1; }
[ -s err.txt ] && { echo "FAIL: diagnostics"; cat err.txt; exit 1; }
awk '
/^-> \([0-9]+\) [rz](M|C1|K0|K2)[12][12] = / {
    name = $3; x = $5 + 0; a = x < 0 ? -x : x; n++
    kind = substr(name, 1, 1); lim = kind == "r" ? 1e-12 : 1e-14
    e = substr(name, 2); e = substr(e, 1, length(e) - 2) "[" substr(e, length(e) - 1, 1) "," substr(e, length(e), 1) "]"
    printf "%s %-8s %s %.1e (limit %.0e)\n", a <= lim ? "ok  " : "FAIL", e, kind == "r" ? "relative difference" : "the paper has 0:", a, lim
    if (a > lim) bad = 1
    if (kind == "r" && a > wr) wr = a
    if (kind == "z" && a > wz) wz = a
}
END {
    printf "largest relative difference %.1e, largest of the paper'\''s zeros %.1e, %d entries\n", wr, wz, n
    exit bad || n != 16
}' echo.txt || fail=1
# ---- 2, 3: the eigenvalues, from their responses (rows: real part, imaginary part; or a column) ----
awk -v ref="$ref" '
function abs(x) { return x < 0 ? -x : x }
BEGIN {
    while ((getline l < ref) > 0) {
        n = split(l, f, " ")
        if (f[1] == "eig") { k = ++ne[f[2]]; re[f[2], k] = f[3]; im[f[2], k] = f[4] }
        if (f[1] == "maxre") mr[f[2]] = f[3]
    }
    speed["Eig0"] = 0; speed["Eig2"] = 2; speed["Eig5"] = 5; speed["Eig8"] = 8
    speed["Weave1"] = 4.2923; speed["Weave2"] = 4.2924; speed["Capsize1"] = 6.0242; speed["Capsize2"] = 6.0243
    sign["Weave1"] = 1; sign["Weave2"] = -1; sign["Capsize1"] = -1; sign["Capsize2"] = 1
}
/^-> \([0-9]+\) (Eig[0-9]|Weave[12]|Capsize[12]) = \[/ {
    name = $3; v = speed[name]; s = $0; sub(/^[^[]*\[/, "", s); sub(/\][ \t]*$/, "", s)
    nr = split(s, rows, ";"); worst = 0; top = -1e300
    for (i = 1; i <= nr; i++) {
        nc = split(rows[i], c, ","); x = c[1] + 0; y = nc > 1 ? c[2] + 0 : 0
        if (x > top) top = x
        if (name ~ /^Eig/) { d = abs(x - re[v, i]) + abs(y - im[v, i]); if (d > worst) worst = d }
    }
    seen[name] = 1
    if (name ~ /^Eig/) {
        ok = nr == 4 && ne[v] == 4 && worst <= 1e-10
        printf "%s v = %g m/s: %d eigenvalues, largest difference from the reference %.1e 1/s (limit 1e-10)\n", ok ? "ok  " : "FAIL", v, nr, worst
    } else {
        d = abs(top - mr[v]); ok = nr == 4 && d <= 1e-10 && top * sign[name] > 0
        printf "%s v = %g m/s: largest real part %.6e 1/s (%s), %.1e from the reference (limit 1e-10)\n", ok ? "ok  " : "FAIL", v, top, (sign[name] > 0 ? "unstable" : "stable"), d
    }
    if (!ok) bad = 1
}
END {
    for (k in speed) if (!(k in seen)) { print "FAIL: no response " k; bad = 1 }
    exit bad
}' echo.txt || fail=1
exit $fail
