#!/bin/sh
# tier: slow
# tests/e2e/ball_in_tube.sh - inputs/ball_in_tube.mg (issue 23): a ball rolling without slip on
# the inside of a freely spinning vertical tube, oriented by Euler parameters, its contact point
# Ba welded to the ball (Point Ba(B), Ba.Translate(Bcm, Rb*Cy>): language.md 4.1/4.2), 15 s at
# absError = relError = 1e-12, starting with a 125 rad/s spin.
# * The velocity of the ball's material point at the wall relative to the tube's point there,
#   written out in the script by the two-point formulas (SlipX, SlipY, SlipZ, independent of how
#   mgc forms v_Ba_N>), stays below 1e-9 m/s in every row; the relative energy drift (Drift)
#   stays below 1e-9; the ball really moves (z spans more than 5 cm, it goes round the tube).
# * The animation table of B (ball_in_tube.3): its centre at Ra - Rb from the axis and N_B
#   orthonormal, to the 7 printed digits (1e-6).
# * The old differentiating rule fails the same test: declared without a frame (`Point Ba`), Ba is
#   differentiated from Bcm (what Translate did for every point before the welded rule), so its
#   velocity is the carrier frame's point there, the rolling constraint says nothing about the
#   ball's spin, and the written-out slip is about Rb*wz = 1.25 m/s (must be above 0.1 m/s).
set -u
. "$(dirname "$0")/lib/common.sh"
mkdir new old
cp "$top/inputs/ball_in_tube.mg" new/
grep -q '^Point          Ba( B ) ' new/ball_in_tube.mg || { echo "FAIL: the declaration of Ba changed; update the test"; exit 1; }
sed 's/^Point          Ba( B ) /Point          Ba      /' new/ball_in_tube.mg > old/ball_in_tube.mg
for d in new old; do
    (cd $d && "$mgc" ball_in_tube.mg > mgc.out 2> mgc.err && ./ball_in_tube -q) || { echo "FAIL: $d"; cat $d/mgc.err; exit 1; }
    [ -s $d/mgc.err ] && { echo "FAIL: diagnostics for $d/ball_in_tube.mg"; cat $d/mgc.err; exit 1; }
done
# columns: t z theta phi' wx wy wz Energy Drift SlipX SlipY SlipZ
measure() {
    awk '$1 + 0 == $1 && NF == 12 { n++; t = $1
            v = $9 < 0 ? -$9 : $9; if (v > drift) drift = v
            for (i = 10; i <= 12; i++) { v = $i < 0 ? -$i : $i; if (v > slip) slip = v }
            if (n == 1 || $2 < zmin) zmin = $2; if (n == 1 || $2 > zmax) zmax = $2
            v = $3 < 0 ? -$3 : $3; if (v > turn) turn = v }
         END { printf "%d %g %.3e %.3e %g %g\n", n, t, slip, drift, zmax - zmin, turn }' "$1"
}
set -- $(measure new/ball_in_tube.1)
echo "welded rule: $1 rows to t = $2 s: |slip| <= $3 m/s (limit 1e-9), |energy drift| <= $4 relative (limit 1e-9), z spans $5 m, |theta| up to $6 deg"
awk -v n=$1 -v t=$2 -v s=$3 -v d=$4 -v z=$5 -v th=$6 'BEGIN { exit !(n == 1501 && t == 15 && s < 1e-9 && d < 1e-9 && z > 0.05 && th > 3600) }' \
    || { echo "FAIL: the ball in the tube"; fail=1; }
awk '$1 + 0 == $1 && NF == 13 { n++
        r = sqrt($2 * $2 + $3 * $3); v = r - 0.04; v = v < 0 ? -v : v; if (v > dr) dr = v
        for (i = 0; i < 3; i++) {
            a = $(5 + 3 * i) * $(5 + 3 * i) + $(6 + 3 * i) * $(6 + 3 * i) + $(7 + 3 * i) * $(7 + 3 * i) - 1
            a = a < 0 ? -a : a; if (a > rows) rows = a
            b = $(5 + i) * $(5 + (i + 1) % 3) + $(8 + i) * $(8 + (i + 1) % 3) + $(11 + i) * $(11 + (i + 1) % 3)
            b = b < 0 ? -b : b; if (b > cols) cols = b }
     }
     END { printf "animation of B: %d rows, |distance from the axis - (Ra - Rb)| <= %.1e m, N_B rows |r|^2 - 1 <= %.1e, dot products of columns <= %.1e (limit 1e-6)\n", n, dr, rows, cols
           exit !(n == 1501 && dr < 1e-6 && rows < 1e-6 && cols < 1e-6) }' new/ball_in_tube.3 || fail=1
set -- $(measure old/ball_in_tube.1)
echo "old rule (Point Ba, differentiated): |slip| up to $3 m/s (must be above 0.1 m/s: the test fails there)"
awk -v s=$3 'BEGIN { exit !(s > 0.1) }' || { echo "FAIL: the old rule passes the slip test"; fail=1; }
exit $fail
