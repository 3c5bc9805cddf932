#!/bin/sh
# tier: slow
# tests/e2e/bicycle.sh - the Whipple bicycle of inputs/whipple_bicycle.mg against the published
# benchmark (Meijaard, Papadopoulos, Ruina and Schwab 2007; issue 24), independently of mgc's
# Linearize (which tests/e2e/bicycle_linear.sh checks on the same script).  About 15 s on a busy machine: mgc derives the model twice (0.2 s each), the rest is gcc
# (the model's C twice, 120 KB each) and the runs.
#  1. mgc --no-main; lib/bicycle_fd.c differentiates its right-hand side about the upright
#     straight run by central differences (Richardson-extrapolated) and compares the 4x4
#     lean/steer state matrix with the one of the published M, C1, K0, K2 at v = 0, 2, 5, 8 m/s:
#     every entry within 1e-11 of the largest entry, every eigenvalue within 1e-10 1/s of
#     tests/data/bicycle_reference.dat; at 4.2923/4.2924 and 6.0242/6.0243 m/s the largest real
#     part has the published sign (the weave and capsize speeds) and is within 1e-10.
#     Measured: 2.3e-14 and 3.0e-13.
#  2. The program, 5 s at 4.6 m/s after a lean rate of 0.5 rad/s (relError = absError = 1e-12):
#     the energy at t = 0 equals its closed form (1e-12 relative), it drifts by less than 1e-9
#     relative, the front wheel stays on the ground within 1e-10 m, the speed starts at 4.6 m/s.
#     Measured: 0, 2e-14, 1e-14 m.
#  3. Self-stability: at 5 m/s the lean of the same start decays (its largest magnitude in the
#     5th second below 1/4 of that in the first); at 3 m/s, below the weave speed, a lean rate of
#     0.01 rad/s grows into an oscillation (lean changes sign at least twice in 3 s, and is more
#     than 10 times larger in the third second than in the first).
set -u
. "$(dirname "$0")/lib/common.sh"
ref="$top/tests/data/bicycle_reference.dat"
fail=0

# ---- 1. finite differences of the right-hand side against the published matrices --------------
mkdir -p fd && cd fd || exit 1
cp "$top/inputs/whipple_bicycle.mg" .
"$mgc" --no-main whipple_bicycle.mg || { echo "FAIL: mgc --no-main whipple_bicycle.mg"; exit 1; }
${CC:-cc} -O2 -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I. -I"$top/runtime" -o bicycle_fd \
    "$top/tests/e2e/lib/bicycle_fd.c" whipple_bicycle.c "$top/build/libmgrt.a" -lm \
    || { echo "FAIL: bicycle_fd.c does not build"; exit 1; }
if ./bicycle_fd "$ref" 1e-11 1e-10; then echo "ok   the linearization by finite differences agrees with the published matrices"
else echo "FAIL: bicycle_fd"; fail=1; fi
cd ..

# ---- 2. energy, contact height, speed ---------------------------------------------------------
# the script with Drift = Energy - E0, E0 its closed form at the start (upright, speed v, lean
# rate phi' only, so psi' = thetaB' = 0 and thetaF' = -v/rF): translation of the total mass,
# the spins IRyy (v/rR)^2 and IFyy (v/rF)^2, the lean rate about the ground line with the
# paper's Txx = M[1,1] = 80.81722 kg m^2, and the heights of the four mass centres.
mkdir -p run && cd run || exit 1
sed -e 's/^Energy = KE + PE.*/&\nConstant       E0 = 0 J\nDrift = Energy - E0/' \
    -e 's/^\(Output  .*FrontHeight m\)$/\1, Drift J/' "$top/inputs/whipple_bicycle.mg" > whipple_bicycle.mg
grep -q '^Drift = Energy - E0' whipple_bicycle.mg && grep -q '^Output.*FrontHeight m, Drift J$' whipple_bicycle.mg \
    || { echo "FAIL: the script with the energy drift was not made"; exit 1; }
"$mgc" whipple_bicycle.mg || { echo "FAIL: mgc whipple_bicycle.mg"; exit 1; }
E0=$(awk 'BEGIN { g = 9.81; v = 4.6; w = 0.5; m = 2 + 85 + 4 + 3
    printf "%.17g", 0.5*m*v*v + 0.5*(0.12/0.3^2 + 0.28/0.35^2)*v*v + 0.5*80.81722*w*w + g*(2*0.3 + 85*0.9 + 4*0.7 + 3*0.35) }')
./whipple_bicycle -q --no-plot --set E0="$E0" --set relError=1e-12 --set absError=1e-12 || { echo "FAIL: the program"; exit 1; }
r=$(awk -v E0="$E0" 'NR > 5 && NF { n++; if (n == 1) { d0 = $7; v0 = $4 }
        d = $7 - d0; if (d < 0) d = -d; if (d > dm) dm = d
        h = $6 < 0 ? -$6 : $6; if (h > hm) hm = h; tl = $1 }
    END { e0 = d0 < 0 ? -d0 : d0
          printf "%d rows to t = %g s: speed %s m/s at t = 0; E(0) - closed form %.1e relative; drift %.2e relative; front contact height up to %.2e m\n", n, tl, v0, e0/E0, dm/E0, hm
          exit !(n == 501 && tl == 5 && v0 == 4.6 && e0/E0 <= 1e-12 && dm/E0 < 1e-9 && hm < 1e-10) }' whipple_bicycle.1)
if [ $? -eq 0 ]; then echo "ok   $r"; else echo "FAIL: $r (limits: 1e-12, 1e-9, 1e-10 m)"; fail=1; fi

# ---- 3. self-stability above the weave speed, weave below it ----------------------------------
./whipple_bicycle -q --no-plot --out v5 --set v=5 || { echo "FAIL: the run at 5 m/s"; fail=1; }
r=$(awk 'NR > 5 && NF { a = $2 < 0 ? -$2 : $2; if ($1 <= 1) m1 = a > m1 ? a : m1; if ($1 >= 4) m5 = a > m5 ? a : m5 }
    END { printf "5 m/s: largest lean %.3f deg in the first second, %.3f deg in the fifth", m1, m5; exit !(m5 < m1/4) }' v5/whipple_bicycle.1)
if [ $? -eq 0 ]; then echo "ok   $r"; else echo "FAIL: $r (should decay)"; fail=1; fi
./whipple_bicycle -q --no-plot --out v3 --set v=3 --set "phi'=0.01" --set tFinal=3 || { echo "FAIL: the run at 3 m/s"; fail=1; }
r=$(awk 'NR > 5 && NF { a = $2 < 0 ? -$2 : $2; if ($1 <= 1) m1 = a > m1 ? a : m1; if ($1 >= 2) m3 = a > m3 ? a : m3
        if ($2 != 0 && s != 0 && ($2 > 0) != (s > 0)) nc++; if ($2 != 0) s = $2 }
    END { printf "3 m/s: largest lean %.4f deg in the first second, %.3f deg in the third, %d sign changes", m1, m3, nc; exit !(m3 > 10*m1 && nc >= 2) }' v3/whipple_bicycle.1)
if [ $? -eq 0 ]; then echo "ok   $r"; else echo "FAIL: $r (should grow and oscillate)"; fail=1; fi
exit $fail
