#!/bin/sh
# tests/e2e/orbit_accept.sh - Test 1b of /work/shared/docs/acceptance-orbit.md (sections 1.3 to 1.6):
# `mgc orbit.mg && ./orbit` on inputs/orbit.mg, then every pass criterion of 1.6 (with the values of
# 1.4 and 1.5) checked on orbit.1, orbit.2, orbit.1.plt, standard output and standard error, and a
# second run without gnuplot on the PATH (language.md 10.2).
# Runs in a scratch directory (tests/run.sh sets MGC_TOP and MGC). Prints every number it measures.
set -u
. "$(dirname "$0")/lib/common.sh"
show() {  # show FILE: print a file indented, for a failure
    [ -s "$1" ] && sed 's/^/     > /' "$1" | head -20
    return 0
}
[ -x "$mgc" ] || { echo "FAIL mgc is not built: $mgc (run make)"; exit 1; }
[ -f "$top/inputs/orbit.mg" ] || { echo "FAIL $top/inputs/orbit.mg is missing"; exit 1; }
if command -v gnuplot >/dev/null 2>&1; then have_gp=1; echo "gnuplot: $(command -v gnuplot)"
else have_gp=0; echo "gnuplot: not installed (the no-gnuplot behaviour is checked instead)"; fi

# ---- 1.4: mgc orbit.mg && ./orbit ----
# in a directory of its own (tests/run.sh keeps its log in the scratch directory)
rm -rf run && mkdir run && cd run || exit 1
cp "$top/inputs/orbit.mg" .
"$mgc" orbit.mg >mgc.out 2>mgc.err
rc=$?
check "mgc orbit.mg exits 0 (got $rc)" test $rc -eq 0
check "mgc prints nothing on stdout or stderr" test ! -s mgc.out -a ! -s mgc.err
show mgc.err
check "mgc wrote orbit.c and ./orbit" test -f orbit.c -a -x orbit
[ -x orbit ] || { echo "no ./orbit: stopping"; exit 1; }
leftover=$(ls -A | grep -v -x -e orbit.mg -e orbit.c -e orbit -e mgc.out -e mgc.err)
check "mgc left no other file in the directory (found: ${leftover:-none})" test -z "$leftover"

./orbit >stdout.txt 2>stderr.txt
rc=$?
check "./orbit exits 0 (got $rc)" test $rc -eq 0
if [ $have_gp = 1 ]; then
    check "./orbit prints nothing on stderr (gnuplot is installed)" test ! -s stderr.txt
else
    check "./orbit prints one note on stderr (no gnuplot)" test "$(wc -l <stderr.txt)" -eq 1
    check "the note names orbit.1.plt" grep -q 'note.*orbit\.1\.plt' stderr.txt
fi
show stderr.txt
for f in orbit.1 orbit.2 orbit.1.plt; do
    check "./orbit wrote $f" test -f $f
done
check "no orbit.2.plt (orbit.2 comes from Output, not OutputPlot)" test ! -e orbit.2.plt
[ -f orbit.1 ] && [ -f orbit.2 ] || { echo "output files missing: stopping"; exit 1; }

# ---- 1.6 (1) and (2): the exact 5 header lines (language.md 10.4; line 5 is empty) ----
cat >want2.hdr <<'EOF'
% FILE: orbit.2
%
%       t            theta            r              x              y          HConstant        KePe
%    (hours)       (degrees)        (km)           (km)           (km)       (kg*m^2/sec)     (Joules)

EOF
cat >want1.hdr <<'EOF'
% FILE: orbit.1
%
%       x              y
%     (km)           (km)

EOF
for k in 1 2; do
    head -n 5 orbit.$k >got$k.hdr
    if cmp -s want$k.hdr got$k.hdr; then echo "ok   orbit.$k: the 5 header lines are exact"
    else echo "FAIL orbit.$k: header lines differ (- expected, + got):"; diff want$k.hdr got$k.hdr | sed 's/^/     /'; fail=1; fi
done

# ---- rows: 241 each, every field printed with " %- 14.6E" ----
# One field of " %- 14.6E" is 15 characters: a blank, a blank or '-', d.dddddd, E, sign, two exponent
# digits, and the blank that pads it to width 14. So a positive value starts with two blanks and each
# row ends with a blank. (mawk has no {n} in regular expressions: the digits are written out.)
tail -n +6 orbit.2 >rows2
tail -n +6 orbit.1 >rows1
for k in 1 2; do
    ncol=7; [ $k = 1 ] && ncol=2
    awk -v ncol=$ncol -v file=orbit.$k '
        BEGIN { d = "[0-9]"; field = " [ -]" d "\\." d d d d d d "E[+-]" d d " "; re = "^(" field ")+$" }
        { n++; if ($0 !~ re || NF != ncol || length($0) != 15 * ncol) { bad++; if (bad <= 3) printf "     bad row %d: [%s]\n", n, $0 } }
        END { printf "     %s: %d rows, %d not in the format \" %%- 14.6E\" x %d\n", file, n, bad, ncol; exit (n == 241 && bad == 0) ? 0 : 1 }
    ' rows$k
    check "orbit.$k: 241 rows, each $ncol fields of \" %- 14.6E\"" test $? -eq 0
done

# ---- print times: t = 0, 0.2, ..., 48 hours (10.4; tStep = 0.2 h, tFinal = 48 h) ----
# tolerance 1E-9 h: every multiple of 0.2 below 48 prints exactly in 7 digits
awk '
    { t = $1 + 0; e = t - 0.2 * (NR - 1); if (e < 0) e = -e; if (e > maxe) maxe = e; if (NR == 1) first = t; last = t }
    END { printf "     orbit.2: first t = %.6f h, last t = %.6f h, largest |t - 0.2*i| = %.3g h\n", first, last, maxe
          exit (first == 0 && last == 48 && maxe <= 1e-9) ? 0 : 1 }
' rows2
check "orbit.2: first row t = 0, last row t = 48, rows every 0.2 h" test $? -eq 0

# ---- orbit.1 holds x, y of orbit.2 (1.4): the same printed text as columns 4 and 5 ----
awk '{ print $4, $5 }' rows2 >xy2
awk '{ print $1, $2 }' rows1 >xy1
check "orbit.1 rows are x, y (columns 4 and 5 of orbit.2)" cmp -s xy1 xy2

# ---- 1.5: HConstant and KePe are conserved ----
# tolerance: every row within 1E-6 relative of 2.955139E+13 (HConstant) and -6.600142E+08 (KePe).
# The deviation from the first row is printed too (the values have 7 digits, so 1E-6 is about one
# unit in the last digit); it is for information only.
awk '
    function abs(v) { return v < 0 ? -v : v }
    { h = $6 + 0; k = $7 + 0; if (NR == 1) { h1 = h; k1 = k }
      dh = abs(h / 2.955139E+13 - 1); if (dh > mh) mh = dh
      dk = abs(k / -6.600142E+08 - 1); if (dk > mk) mk = dk
      fh = abs(h / h1 - 1); if (fh > mfh) mfh = fh
      fk = abs(k / k1 - 1); if (fk > mfk) mfk = fk }
    END { printf "     HConstant: largest relative deviation %.3g from 2.955139E+13, %.3g from the first row (%.6E)\n", mh, mfh, h1
          printf "     KePe:      largest relative deviation %.3g from -6.600142E+08, %.3g from the first row (%.6E)\n", mk, mfk, k1
          exit (mh <= 1e-6 && mk <= 1e-6) ? 0 : 1 }
' rows2
check "HConstant and KePe within 1E-6 relative of 2.955139E+13 and -6.600142E+08 in every row" test $? -eq 0

# ---- 1.5: perigee and apogee ----
# smallest r: 42108.00 km at t = 0 (tolerance 0.005 km, half a unit of the 0.01 km shown); no other
# row below it. Largest r: 78554.66 km (tolerance 0.01 km) at t = 20.4 h.
awk '
    function abs(v) { return v < 0 ? -v : v }
    { t = $1 + 0; r = $3 + 0
      if (NR == 1 || r < rmin) { rmin = r; tmin = t }
      if (NR == 1 || r > rmax) { rmax = r; tmax = t }
      if (abs(t - 41) < 1e-6) r41 = r }
    END { printf "     smallest r = %.2f km at t = %.1f h (next perigee row t = 41.0 h: r = %.2f km)\n", rmin, tmin, r41
          printf "     largest r = %.2f km at t = %.1f h (reference 78554.66 km at 20.4 h)\n", rmax, tmax
          exit (tmin == 0 && abs(rmin - 42108) <= 0.005 && abs(rmax - 78554.66) <= 0.0100001 && abs(tmax - 20.4) < 1e-6) ? 0 : 1 }
' rows2
check "smallest r = 42108.00 km at t = 0; largest r = 78554.66 +- 0.01 km at t = 20.4 h" test $? -eq 0

# ---- 1.5: one orbit: theta crosses 360 degrees between the rows at 40.8 h (356.784) and 41.0 h (360.221) ----
awk '
    { t = $1 + 0; th = $2 + 0
      if (!found && th >= 360) { found = 1; t1 = t; th1 = th; t0 = tp; th0 = thp }
      tp = t; thp = th }
    END { if (!found) { print "     theta never reaches 360 degrees"; exit 1 }
          printf "     theta = %.3f deg at t = %.1f h, %.3f deg at t = %.1f h\n", th0, t0, th1, t1
          exit (t0 > 40.8 - 1e-6 && t0 < 40.8 + 1e-6 && t1 > 41 - 1e-6 && t1 < 41 + 1e-6) ? 0 : 1 }
' rows2
check "theta crosses 360 degrees between the rows at t = 40.8 h and t = 41.0 h" test $? -eq 0

# ---- 1.4: reference rows; tolerance 1 km for r, x, y and 0.01 degree for theta ----
# (the row at t = 0 is the first row shown in 1.4)
awk '
    function abs(v) { return v < 0 ? -v : v }
    BEGIN { n = split("0 10 20.4 24 48", T, " ")
            split("0 120.9762 179.5379 197.5496 456.3328", TH, " ")
            split("42108 64919.951 78554.659 77004.616 56716.872", R, " ")
            split("42108 -33413.117 -78552.104 -73420.541 -6256.050", X, " ")
            split("0 55661.151 633.576 -23219.284 56370.785", Y, " ")
            ok = 1 }
    { for (i = 1; i <= n; i++) if (abs($1 - T[i]) < 1e-6) {
          seen[i] = 1
          dth = $2 - TH[i]; dr = $3 - R[i]; dx = $4 - X[i]; dy = $5 - Y[i]
          printf "     t = %4.1f h: theta %9.4f (%+.4f)  r %10.3f (%+.3f)  x %11.3f (%+.3f)  y %10.3f (%+.3f)\n", \
                 $1, $2, dth, $3, dr, $4, dx, $5, dy
          if (abs(dth) > 0.01 || abs(dr) > 1 || abs(dx) > 1 || abs(dy) > 1) ok = 0 } }
    END { for (i = 1; i <= n; i++) if (!seen[i]) { printf "     no row at t = %s h\n", T[i]; ok = 0 }
          exit ok ? 0 : 1 }
' rows2
check "rows at t = 0, 10, 20.4, 24, 48 h: r, x, y within 1 km, theta within 0.01 degree" test $? -eq 0

# ---- 1.6 (4) and 1.4: the plot script plots y against x from orbit.1 ----
if [ -f orbit.1.plt ]; then
    check "orbit.1.plt names the data file orbit.1" grep -q '"orbit\.1"' orbit.1.plt
    check "orbit.1.plt plots column 2 (y) against column 1 (x)" grep -q 'using 1:2' orbit.1.plt
fi

# ---- 10.5: standard output is lines 3 to 5 of orbit.1, then its rows ----
tail -n +3 orbit.1 >want.stdout
check "stdout is lines 3.. of orbit.1 ($(wc -l <stdout.txt) lines)" cmp -s want.stdout stdout.txt

# ---- 10.2: the plot ----
if [ $have_gp = 1 ]; then
    size=$(wc -c <orbit.1.png 2>/dev/null || echo 0)
    echo "     orbit.1.png: $size bytes"
    check "orbit.1.png exists and is more than 5000 bytes" test "$size" -gt 5000
else
    check "no orbit.1.png without gnuplot" test ! -e orbit.1.png
fi

# ---- 10.2: a second run with no gnuplot on the PATH, in another directory ----
# ./orbit needs nothing on the PATH except gnuplot, so PATH=/nonexistent hides it.
mkdir nogp
(cd nogp && PATH=/nonexistent ../orbit >stdout.txt 2>stderr.txt)
rc=$?
check "without gnuplot on the PATH: ./orbit exits 0 (got $rc)" test $rc -eq 0
echo "     stderr: $(cat nogp/stderr.txt)"
check "without gnuplot: exactly one line on stderr ($(wc -l <nogp/stderr.txt))" test "$(wc -l <nogp/stderr.txt)" -eq 1
check "without gnuplot: the line is a note naming orbit.1.plt" grep -q 'note.*orbit\.1\.plt' nogp/stderr.txt
check "without gnuplot: orbit.1.plt is kept" cmp -s orbit.1.plt nogp/orbit.1.plt
check "without gnuplot: orbit.1 and orbit.2 are the same as in the first run" \
    sh -c 'cmp -s orbit.1 nogp/orbit.1 && cmp -s orbit.2 nogp/orbit.2'
check "without gnuplot: the same standard output" cmp -s stdout.txt nogp/stdout.txt
check "without gnuplot: no orbit.1.png" test ! -e nogp/orbit.1.png

[ $fail = 0 ] && echo "orbit_accept: all criteria hold"
exit $fail
