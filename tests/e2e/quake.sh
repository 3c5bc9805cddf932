#!/bin/sh
# The building in an earthquake (acceptance-orbit.md 2.5): three methods (F = m a,
# Kane, Lagrange) x three frequency ratios, in separate directories.  For each run:
# exit 0, the exact header and 15001 rows from 0 to 150 s; x at 10, 30, 60 s within
# 1e-5 m of the exact solution; the steady-state amplitude (max |x| for t >= 100 s)
# within 0.5 % of A*r^2/sqrt((1-r^2)^2+(2*zeta*r)^2); the three methods within 1e-6 m
# row by row.
set -u
fail=0
for ratio in 0.8 1.0 1.2; do
    case $ratio in
        0.8) ref="-0.0511804 -0.1063255 0.1733572"; X=0.173544 ;;
        1.0) ref="-0.2329828 0.9034112 -0.8119142"; X=1.000000 ;;
        1.2) ref="0.3766687 -0.0052706 0.0777992"; X=0.315741 ;;
    esac
    for m in fma kane lagrange; do
        d="r$ratio/$m"; mkdir -p "$d"
        sed "s/ratio = 0.8 noUnits/ratio = $ratio noUnits/" "$MGC_TOP/inputs/quake_$m.mg" > "$d/quake_$m.mg"
        (cd "$d" && "$MGC" "quake_$m.mg" && "./quake_$m" -q) || { echo "FAIL $d: mgc or the program failed"; fail=1; continue; }
        f="$d/quake_$m.1"
        hdr=$(sed -n 3,5p "$f")
        want=$(printf '%%       t              x             x'"''"'\n%%     (sec)           (m)          (m/s^2)\n')
        [ "$hdr" = "$want" ] || { echo "FAIL $f: header"; printf '%s\n' "$hdr"; fail=1; }
        rows=$(tail -n +6 "$f" | wc -l)
        [ "$rows" -eq 15001 ] || { echo "FAIL $f: $rows rows, not 15001"; fail=1; }
        tail -n +6 "$f" | awk -v ref="$ref" -v X="$X" -v name="$f" '
            BEGIN { split(ref, r, " ") }
            NR == 1 && $1 != 0 { print "FAIL " name ": first row at t = " $1; bad = 1 }
            { t = $1 + 0 }
            t == 10 { e = $2 - r[1]; if (e < 0) e = -e; d1 = e }
            t == 30 { e = $2 - r[2]; if (e < 0) e = -e; d2 = e }
            t == 60 { e = $2 - r[3]; if (e < 0) e = -e; d3 = e }
            t >= 100 { a = $2 < 0 ? -$2 : $2; if (a > amp) amp = a }
            END {
                last = t
                if (last != 150) { print "FAIL " name ": last row at t = " last; bad = 1 }
                if (d1 > 1e-5 || d2 > 1e-5 || d3 > 1e-5) { printf "FAIL %s: x(10,30,60) off by %.2e %.2e %.2e\n", name, d1, d2, d3; bad = 1 }
                rel = (amp - X) / X; if (rel < 0) rel = -rel
                if (rel > 0.005) { printf "FAIL %s: amplitude %.6f vs %.6f\n", name, amp, X; bad = 1 }
                printf "%s: x(10,30,60) errors %.1e %.1e %.1e m, amplitude %.6f m (closed form %.6f, %.3f %%)\n", name, d1, d2, d3, amp, X, 100 * rel
                exit bad
            }' || fail=1
    done
    for m in kane lagrange; do
        paste "r$ratio/fma/quake_fma.1" "r$ratio/$m/quake_$m.1" | tail -n +6 | awk -v name="r$ratio $m" '
            { d = $2 - $5; if (d < 0) d = -d; if (d > worst) worst = d }
            END { printf "%s vs fma: largest difference in x %.2e m\n", name, worst; exit worst > 1e-6 }' || { echo "FAIL r$ratio: $m and fma differ"; fail=1; }
    done
done
exit $fail
