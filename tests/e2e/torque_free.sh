#!/bin/sh
# A torque-free asymmetric body (inputs/torque_free_body.mg, Ixx < Iyy < Izz, body-XYZ
# angles, Kane): its angular momentum vector in N and its kinetic energy stay within 1e-8
# of their initial values (relative) over 20 s at relError 1e-12, absError 1e-14.
# Started spinning about the intermediate axis By> (= -Nx>) with a small perturbation it
# flips (Dot(By>, Nx>) reaches the other sign); started about the major axis Bz> (= Nz>)
# it does not (Dot(Bz>, Nz>) stays above 0.99).
set -u
fail=0
cp "$MGC_TOP/inputs/torque_free_body.mg" .
"$MGC" torque_free_body.mg || { echo "FAIL: mgc"; exit 1; }
check() {   # $1: label, $2: what to require of ByNx/BzNz
    tail -n +6 torque_free_body.1 | awk -v label="$1" -v mode="$2" '
        { h = $2 < 0 ? -$2 : $2; k = $3 < 0 ? -$3 : $3; if (h > mh) mh = h; if (k > mk) mk = k
          if (NR == 1 || $4 > byx) byx = $4; if (NR == 1 || $4 < byn) byn = $4; if (NR == 1 || $5 < bzn) bzn = $5
          q = $6 < 0 ? -$6 : $6; if (q > mq) mq = q; n++ }
        END { printf "%s: %d rows, |H - H0|/|H0| <= %.2e, |KE - KE0|/KE0 <= %.2e, Dot(By>,Nx>) in [%.4f, %.4f], min Dot(Bz>,Nz>) %.4f, max |q2| %.1f deg\n", label, n, mh, mk, byn, byx, bzn, mq
              bad = !(mh < 1e-8 && mk < 1e-8 && n == 2001)
              if (mode == "flip") bad = bad || !(byn < -0.99 && byx > 0.9) || mq > 80
              if (mode == "stay") bad = bad || !(bzn > 0.99)
              exit bad }'
}
./torque_free_body -q && check "intermediate axis" flip || { echo "FAIL: intermediate axis"; fail=1; }
./torque_free_body -q --set q3=0 --set wx=0.01 --set wy=0.01 --set wz=2 && check "major axis" stay || { echo "FAIL: major axis"; fail=1; }
exit $fail
