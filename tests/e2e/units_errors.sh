#!/bin/sh
# Dimension errors (language.md 9.6): each script of tests/units/ is rejected with the
# exact first line of its .expect (file:line:col: error: message), exit status 1, the
# note naming --units=warn, and no C file; with --units=warn it is accepted (exit 0)
# with the same message as a warning; with --units=off nothing is reported.
# Every model of inputs/ passes the check.
set -u
fail=0; n=0
for src in "$MGC_TOP"/tests/units/*.mg; do
    name=$(basename "$src"); exp=$(cat "${src%.mg}.expect")
    cp "$src" .
    "$MGC" --no-build "$name" 2> err.txt; rc=$?
    got=$(grep -E '^[^ ]+:[0-9]+:[0-9]+: (error|warning)' err.txt | head -1)
    [ $rc -eq 1 ] || { echo "FAIL $name: exit $rc"; fail=1; }
    [ "$got" = "$exp" ] || { echo "FAIL $name: got '$got', want '$exp'"; fail=1; }
    grep -q "note: the check can be relaxed with --units=warn" err.txt || { echo "FAIL $name: no note"; fail=1; }
    [ -e "${name%.mg}.c" ] && { echo "FAIL $name: a C file was written"; fail=1; }
    "$MGC" --no-build --units=warn "$name" 2> warn.txt; rc=$?
    wexp=$(printf '%s\n' "$exp" | sed 's/: error: /: warning: /')
    [ $rc -eq 0 ] || { echo "FAIL $name: --units=warn exit $rc"; cat warn.txt; fail=1; }
    grep -qxF "$wexp" warn.txt || { echo "FAIL $name: --units=warn gave no warning '$wexp'"; fail=1; }
    "$MGC" --no-build --units=off "$name" 2> off.txt; rc=$?
    [ $rc -eq 0 ] && ! grep -q dimension off.txt || { echo "FAIL $name: --units=off"; fail=1; }
    rm -f ./*.c; n=$((n + 1))
done
echo "$n dimension-error scripts checked"
for src in "$MGC_TOP"/inputs/*.mg; do
    "$MGC" --no-build "$src" > /dev/null 2> err.txt || { echo "FAIL: $(basename "$src") does not pass"; cat err.txt; fail=1; }
    if grep -qE 'dimension|unit .* does not match|must be' err.txt; then echo "FAIL: $(basename "$src") has a dimension diagnostic"; fail=1; fi
done
rm -f ./*.c
# the earthquake's negative check (acceptance-orbit.md 2.5)
sed "s/(beq\*x' + keq\*x)/(beq*x + keq*x)/" "$MGC_TOP/inputs/quake_fma.mg" > quake_fma.mg
"$MGC" quake_fma.mg 2> err.txt; rc=$?
want="quake_fma.mg:12:18: error: dimension mismatch in a sum: 'beq*x' is kg*m/s, 'keq*x' is kg*m/s^2"
[ $rc -eq 1 ] && [ "$(grep -E '^quake_fma.mg:' err.txt | head -1)" = "$want" ] || { echo "FAIL: quake negative check"; cat err.txt; fail=1; }
[ -e quake_fma.c ] || [ -e quake_fma ] && { echo "FAIL: quake_fma.c or the program was written"; fail=1; }
exit $fail
