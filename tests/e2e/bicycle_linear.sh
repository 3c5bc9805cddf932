#!/bin/sh
# tests/e2e/bicycle_linear.sh - the linear analysis of inputs/whipple_bicycle.mg (issue 24): its
# Linearize of Kane's equations about the upright straight run gives the benchmark's M, C1, K0
# and K2 (Meijaard, Papadopoulos, Ruina and Schwab 2007; the published values in
# tests/data/bicycle_reference.dat): each entry within 1e-12 relative of the published one, the
# paper's zeros exactly 0 or below 1e-14 in magnitude.  The script is run by mgc --echo --no-build
# with a line per entry appended, EvaluateToNumber(M[i,j])/published - 1 (or the entry itself
# where the paper has 0), so that the figures do not depend on the digits a response prints.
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
exit $fail
