#!/bin/sh
# acceptance-orbit.md 1.7-1.8: orbit_kane and orbit_lagrange (and the same Kane model
# with ODE(Kane, r'', theta'') solved numerically at every step) run with status 0 and
# write NAME.2 with the header of orbit.2 (but line 1), every value within 1e-6 times
# the largest magnitude of its column in orbit.2.
set -u
fail=0
mkdir -p ref && (cd ref && "$MGC" "$MGC_TOP/inputs/orbit.mg" && ./orbit -q --no-plot) || { echo "FAIL: orbit"; exit 1; }
sed -e '/^Solve( Kane/d' -e "s/^ODE() orbit_kane/ODE( Kane, r'', theta'' ) orbit_implicit/" "$MGC_TOP/inputs/orbit_kane.mg" > orbit_implicit.mg
for name in orbit_kane orbit_lagrange orbit_implicit; do
    src="$MGC_TOP/inputs/$name.mg"; [ -f "$src" ] || src="$PWD/$name.mg"
    mkdir -p "$name" && (cd "$name" && "$MGC" "$src" && "./$name" -q --no-plot) || { echo "FAIL: $name did not build or run"; fail=1; continue; }
    if [ "$(sed -n 2,5p "$name/$name.2")" != "$(sed -n 2,5p ref/orbit.2)" ]; then echo "FAIL: $name.2 header differs"; fail=1; fi
    [ "$(sed -n 1p "$name/$name.2")" = "% FILE: $name.2" ] || { echo "FAIL: $name.2 line 1"; fail=1; }
    paste ref/orbit.2 "$name/$name.2" | tail -n +6 | awk -v name="$name" '
        { n = NF / 2; for (i = 1; i <= n; i++) { a = $i < 0 ? -$i : $i; if (a > mx[i]) mx[i] = a; d = $i - $(i + n); if (d < 0) d = -d; if (d > dmax[i]) dmax[i] = d } rows++ }
        END { bad = 0; worst = 0
              for (i = 1; i <= n; i++) { r = mx[i] > 0 ? dmax[i] / mx[i] : dmax[i]; if (r > worst) worst = r; if (r > 1e-6) bad = 1 }
              printf "%s: %d rows, largest difference %.2e of a column maximum (limit 1e-6)\n", name, rows, worst
              exit bad || rows != 241 }' || { echo "FAIL: $name differs from orbit"; fail=1; }
done
exit $fail
