#!/bin/sh
# tests/e2e/corpus.sh - the real-style scripts of tests/scripts/ (problem-set style, language.md's
# CORE statements) compile as written, and each checks what can be checked:
#   rolling_disk_wxyz      change of variables to wx, wy, wz, SolveDt rolling: energy constant,
#                          mgc --check below 1e-9, the short equations of the change of variables
#   two_wheeled_robot      equal motor torques from rest: v = 2*Tm/r/(mB+2*mW+2*Jw/r^2)*t, straight
#                          (y = 0, qA = 0), mgc --check below 1e-9
#   spinning_body_ode      SetRotationMatrixODE and Rotate(N, BodyXYZ, ...): the same angular
#                          velocity; KE = 4.065 J and |H| = sqrt(16.37) kg*m^2/s conserved; Euler's
#                          equations by FactorQuadratic on the whole array; --check below 1e-9
#   core_tour              the CORE statements the others do not use (a crane-like arm), derivation
#                          only: closed forms of F_B, the resultant moment, sinDegrees(30)+floor(2.5),
#                          EvaluateAtInput(mH*g) = 196.2, the math functions of 8 (sum 15), Constrain
#   double_pendulum_derive derivation only: Kane - Lagrange = [0; 0] (Expand on an array), the
#                          .all transcript equals --echo up to its Save line, .html escapes '>'
set -u
. "$(dirname "$0")/lib/common.sh"
ok() { echo "ok   $1"; }
bad() { echo "FAIL $1"; fail=1; }
rows() { awk '!/^ *[-a-zA-Z(%]/ && NF > 1' "$1"; }
check_below() {     # mgc --check FILE: the largest relative difference below 1e-9
    "$mgc" --check "$1.mg" > check.txt 2>&1 || { bad "$1: mgc --check failed"; cat check.txt; return; }
    tail -1 check.txt | awk -v f="$1" '/^max relative difference: / { d = $4 + 0; printf "     %s: --check %s\n", f, $4; exit !(d < 1e-9) } { exit 1 }' \
        || { bad "$1: --check"; cat check.txt; }
}
has() {             # a response of FILE's transcript, exactly
    grep -qxF -- "$2" "$1.txt" || { bad "$1: no response '$2'"; }
}
for f in rolling_disk_wxyz two_wheeled_robot spinning_body_ode core_tour double_pendulum_derive; do
    cp "$top/tests/scripts/$f.mg" .
    "$mgc" --echo $f.mg > $f.txt 2> $f.err || { bad "$f: mgc"; cat $f.err; continue; }
    [ -s $f.err ] && { bad "$f: diagnostics"; cat $f.err; continue; }
    if [ -x ./$f ]; then ./$f > /dev/null || { bad "$f: ./$f"; continue; }; fi
    case $f in
    rolling_disk_wxyz)
        has $f "-> (64) Dynamics[2] = 2*J*wy' + r^2*wx*wz*m + r^2*m*wy'"
        has $f "-> (65) Dynamics[3] = J*(wz'+wx*wy-wx*wz*sin(qB)/cos(qB)) + wx*wy*J"
        rows $f.1 | awk '{ if (NR == 1) e0 = $3; d = ($3 - e0)/e0; if (d < 0) d = -d; if (d > w) w = d; n++ }
            END { printf "     rolling disk: %d rows, energy %.7g J constant within %.1e (limit 1e-6)\n", n, e0, w; exit !(n == 9 && w < 1e-6) }' \
            || bad "$f: energy"
        check_below $f ;;
    two_wheeled_robot)
        rows $f.1 | awk '{ d = $2 - $3*$1; if (d < 0) d = -d; if (d > w) w = d; s = $4*$4 + $5*$5 + $6*$6; if (s > z) z = s; n++ }
            END { printf "     robot: %d rows, |v - Accel*t| <= %.1e m/s (limit 1e-6), y, qA, Slip zero (%g)\n", n, w, z; exit !(n == 5 && w < 1e-6 && z == 0) }' \
            || bad "$f: v = Accel*t"
        check_below $f ;;
    spinning_body_ode)
        has $f "-> (47) Dynamics[1] = Ixx*wx' - wy*wz*(Iyy-Izz)"
        has $f "-> (51) Euler = [Ixx*wx' - wy*wz*(Iyy-Izz);  Iyy*wy' + wx*wz*(Ixx-Izz);  Izz*wz' - wx*wy*(Ixx-Iyy)]"
        rows $f.1 | awk '{ a = ($2 - 4.065)/4.065; b = ($3 - sqrt(16.37))/sqrt(16.37); if (a < 0) a = -a; if (b < 0) b = -b
                          if (a > wa) wa = a; if (b > wb) wb = b; c = $4 < 0 ? -$4 : $4; if (c > wc) wc = c; n++ }
            END { printf "     spinning body: %d rows, KE within %.1e, |H| within %.1e (limit 1e-6), |w_C_N> - w_B_N>|^2 <= %.1e (limit 1e-12)\n", n, wa, wb, wc
                  exit !(n == 6 && wa < 1e-6 && wb < 1e-6 && wc < 1e-12) }' || bad "$f: conservation"
        check_below $f ;;
    core_tour)
        has $f "-> (23) F_B = [1, 0, 0;  0, sqrt(3)/2, 1/2;  0, -1/2, sqrt(3)/2]"
        has $f "-> (73) Reach2 = Lb^2"
        has $f "-> (75) Partials = [Lb*cos(qB)*Ay>;  Lb*Bz>;  -Nz>]"
        has $f "-> (83) Mnet> = 0>"
        has $f "-> (95) Tilt = 180*asin(Lb*sin(qB)/sqrt(Lb^2))/pi + 2.5"
        has $f "-> (97) Mass = 196.2"
        has $f "-> (99) Misc = 15"
        has $f "-> (103) uy = ux" ;;
    double_pendulum_derive)
        [ -e $f.c ] && bad "$f: a program for a derivation"
        has $f "-> (38) Zero = [0;  0]"
        n=$(grep -c '' $f.all)
        head -n "$n" $f.txt | cmp -s - $f.all || bad "$f: .all is not the transcript up to its Save"
        tail -1 $f.all | grep -q 'Save double_pendulum_derive.all' || bad "$f: .all does not end with its Save line"
        grep -qF 'P.Translate( No, La*Ax&gt; )' $f.html && ! grep -qF 'La*Ax>' $f.html || bad "$f: .html escapes" ;;
    esac
    ok "$f"
done
exit $fail
