#!/bin/sh
# The user's workflow (issue 9):
# - `make install PREFIX=...` installs mgc, libmgrt, mgrt.h and the man pages mgc(1) and
#   mgc-run(7); the installed mgc builds and runs a copy of inputs/orbit.mg in another
#   directory, with no source tree;
# - --set "m=300 kg" and --set m=300 kg scale H = m*r^2*theta' by 1.5 as physics says;
#   --set "theta'=0.25 rad/hour" gives a smaller r_max than 0.3 rad/hour; bad --set values
#   exit 2; runs with different --out folders keep both results.
set -u
fail=0
prefix="$PWD/prefix"
make -s -C "$MGC_TOP" install PREFIX="$prefix" > install.log 2>&1 || { echo "FAIL: make install"; cat install.log; exit 1; }
for f in bin/mgc lib/libmgrt.a include/mgrt.h share/man/man1/mgc.1 share/man/man7/mgc-run.7; do
    [ -f "$prefix/$f" ] || { echo "FAIL: $f not installed"; fail=1; }
done
mkdir -p elsewhere && cp "$MGC_TOP/inputs/orbit.mg" elsewhere/
(cd elsewhere && "$prefix/bin/mgc" orbit.mg && ./orbit -q --no-plot) || { echo "FAIL: the installed mgc"; fail=1; }
[ "$(wc -l < elsewhere/orbit.2)" -eq 246 ] && echo "installed mgc: orbit.2 has 241 rows" || { echo "FAIL: installed run"; fail=1; }
cd elsewhere
H() { tail -n +6 "$1" | head -1 | awk '{ print $6 }'; }
rmax() { tail -n +6 "$1" | awk '$3 > m { m = $3 } END { print m }'; }
./orbit -q --no-plot --out a || fail=1
./orbit -q --no-plot --out b --set "m=300 kg" || fail=1
./orbit -q --no-plot --out c --set m=300 kg || fail=1
./orbit -q --no-plot --out d --set "theta'=0.25 rad/hour" || fail=1
h0=$(H a/orbit.2); h1=$(H b/orbit.2); h2=$(H c/orbit.2)
awk -v a="$h0" -v b="$h1" -v c="$h2" 'BEGIN { r = b / a; s = c / a; printf "H: %s, with m = 300 kg %s and %s (ratios %.6f, %.6f; expected 1.5)\n", a, b, c, r, s
    exit !(r > 1.499999 && r < 1.500001 && s > 1.499999 && s < 1.500001) }' || { echo "FAIL: --set m"; fail=1; }
r0=$(rmax a/orbit.2); r1=$(rmax d/orbit.2)
awk -v a="$r0" -v b="$r1" 'BEGIN { printf "r_max: %s km at 0.3 rad/hour, %s km at 0.25 rad/hour\n", a, b; exit !(b < a) }' || { echo "FAIL: --set theta'"; fail=1; }
[ -f a/orbit.1 ] && [ -f b/orbit.1 ] && [ -f d/orbit.2 ] || { echo "FAIL: --out folders"; fail=1; }
cmp -s a/orbit.2 b/orbit.2 && { echo "FAIL: --out runs are the same"; fail=1; }
for bad in "m=abc" "nosuch=1" "m=300 m" "theta'=1 km" "tStep=-1"; do
    ./orbit -q --no-plot --out e --set "$bad" 2> err.txt; rc=$?
    [ $rc -eq 2 ] && [ "$(wc -l < err.txt)" -eq 1 ] || { echo "FAIL: --set \"$bad\" exit $rc"; cat err.txt; fail=1; }
    echo "--set \"$bad\": exit 2: $(cat err.txt)"
done
exit $fail
