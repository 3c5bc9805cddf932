#!/bin/sh
# tests/e2e/animate.sh - Animate (language.md 11.2) and NAME.in (10.4), issue 15, with
# inputs/rolling_disk_animate.mg: the animation table's column names, order and numbering
# (after the Output lists), its positions equal to Outputs of the same expressions, N_D[1,2]
# equal to an Output of Dot(Nx>, Dy>) (a transposed matrix would differ), a rotation matrix
# that is orthonormal in every row (to the 7 printed digits in the table, and to 1e-9 at 1000
# random states through the embedding API), and NAME.in in the layout of 10.4.  Also: with no
# Output, NAME.1 is the default table and Animate's lists follow; Animate(N, No) animates every
# body, then every other frame, then every particle and point; --record writes NAME.in.
# The same NAME.in from NAME.m and NAME.py: tests/e2e/targets_record.sh (slow tier).
set -u
. "$(dirname "$0")/lib/common.sh"
n=rolling_disk_animate
cp "$top/inputs/$n.mg" .
"$mgc" $n.mg 2>err.txt
check "$n.mg compiles without a diagnostic" test $? -eq 0 -a ! -s err.txt
./$n -q
check "the Output list is $n.1, the animation $n.2, and nothing more" test -s $n.1 -a -s $n.2 -a ! -e $n.3
check "line 3 of $n.2: the column names of 11.2" test "$(sed -n 3p $n.2)" = "%       t         P_No_Do[1]     P_No_Do[2]     P_No_Do[3]      N_D[1,1]       N_D[1,2]       N_D[1,3]       N_D[2,1]       N_D[2,2]       N_D[2,3]       N_D[3,1]       N_D[3,2]       N_D[3,3]"
check "line 4 of $n.2: sec, m and noUnits" test "$(sed -n 4p $n.2)" = "%     (sec)           (m)            (m)            (m)         (noUnits)      (noUnits)      (noUnits)      (noUnits)      (noUnits)      (noUnits)      (noUnits)      (noUnits)      (noUnits)"
check "101 rows in both tables" test "$(tail -n +6 $n.1 | wc -l)" -eq 101 -a "$(tail -n +6 $n.2 | wc -l)" -eq 101
tail -n +6 $n.1 > out1.txt; tail -n +6 $n.2 > out2.txt
check "t and the position of Do equal the Output of the same expressions, in every row" \
    test "$(awk '{ print $1, $2, $3, $4 }' out1.txt)" = "$(awk '{ print $1, $2, $3, $4 }' out2.txt)"
check "N_D[1,2] equals the Output of Dot(Nx>, Dy>) in every row" test "$(awk '{ print $5 }' out1.txt)" = "$(awk '{ print $6 }' out2.txt)"
check "  ... and the disk does turn (N_D[1,2] is not 0 throughout)" awk '$6 > 0.1 || $6 < -0.1 { found = 1 } END { exit !found }' out2.txt
check "R R^T = 1 to the printed digits (2e-6) in every row, det R = 1" awk '{
    for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) R[i, j] = $(5 + 3*i + j)
    for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) { s = -(i == j); for (k = 0; k < 3; k++) s += R[i, k]*R[j, k]; if (s > 2e-6 || s < -2e-6) bad = 1 }
    d = R[0,0]*(R[1,1]*R[2,2] - R[1,2]*R[2,1]) - R[0,1]*(R[1,0]*R[2,2] - R[1,2]*R[2,0]) + R[0,2]*(R[1,0]*R[2,1] - R[1,1]*R[2,0])
    if (d - 1 > 2e-6 || d - 1 < -2e-6) bad = 1 } END { exit bad }' out2.txt

# the same columns at 1000 random states, in double precision, through the embedding API
mkdir -p emb && cd emb && sed "s/^ODE()  *$n/ODE() rd/" ../$n.mg > rd.mg
"$mgc" --no-main rd.mg 2>/dev/null
cat > host.c <<'C'
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "rd.h"

int main(void)
{
    double c[rd_NCONST], y[rd_NSTATE], col[rd_NCOLS], worst = 0;
    if (rd_init(c, y) != 0)
        return 1;
    srand(15);
    for (int trial = 0; trial < 1000; trial++) {
        for (int i = 0; i < rd_NSTATE; i++)
            y[i] = 20.0 * rand() / RAND_MAX - 10.0;
        if (rd_output(0, y, c, col) != 0)
            return 1;
        const double *R = col + 5 + 4;              /* list 2: t, 3 positions, then N_D */
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                double s = -(i == j);
                for (int k = 0; k < 3; k++)
                    s += R[3 * i + k] * R[3 * j + k];
                if (fabs(s) > worst)
                    worst = fabs(s);
            }
        if (fabs(R[1] - col[4]) > 1e-15)            /* N_D[1,2] and Dot(Nx>, Dy>) */
            return 1;
    }
    printf("max |R R^T - 1| over 1000 random states: %.2e (limit 1e-9)\n", worst);
    return !(worst < 1e-9);
}
C
${CC:-cc} -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I"$top/runtime" -o host host.c rd.c "$top/build/libmgrt.a" -lm 2>cc.err
check "the embedding host builds" test -x host
./host
check "R R^T = 1 to 1e-9 at 1000 random states; N_D[1,2] = Dot(Nx>, Dy>) there" test $? -eq 0
cd ..

# NAME.in, exactly as 10.4 lays it out
cat > want.in <<'EOF2'
File: rolling_disk_animate.in
----------------------------------------------------------+------------------
Description          Quantity             Units           | Value
----------------------------------------------------------|------------------
Constant             g                    m/s^2           |  9.81
Constant             R                    m               |  0.3
Initial Value        q1                   deg             |  0
Initial Value        q1'                  rad/s           |  1
Initial Value        q2                   deg             |  20
Initial Value        q2'                  rad/s           |  0
Initial Value        q3                   deg             |  0
Initial Value        q3'                  rad/s           |  8
Initial Value        x                    m               |  0
Initial Value        y                    m               |  0

Initial Time         tInitial             sec             |  0
Final Time           tFinal               s               |  2
Integration Step     tStep                s               |  0.02
Absolute Error       absError                             |  1e-10
Relative Error       relError                             |  1e-10
----------------------------------------------------------+------------------
EOF2
check "$n.in: the record of 10.4 (alphabetical, case ignored; script units)" cmp -s want.in $n.in
[ $fail -eq 0 ] || diff want.in $n.in
check "$n.in: Quantity at column 22, Units at 43, '|' at 59" awk '/\|/ && !/^-/ { if (index($0, "|") != 59) bad = 1 } /^(Constant|Initial Value) / { if (substr($0, 21, 2) !~ /^ [^ ]/) bad = 1 } END { exit bad }' $n.in
./$n -q --set "q2=30 deg" --set "R=40 cm"
check "$n.in after --set: the values the run used, in the script's units" sh -c "grep -q '^Initial Value        q2                   deg             |  30\$' $n.in && grep -q '^Constant             R                    m               |  0.4\$' $n.in"

# no Output: the default table is NAME.1; Animate(N, No) animates every body, then every
# frame other than N, then every particle and point, in declaration order
cat > order.mg <<'EOF2'
NewtonianFrame N
Point          P( N )
RigidFrame     F
RigidBody      B
Particle       Q
Constant       k = 2, L = 1 m
Variable       q'', z''
F.RotateX( N, q );   B.RotateZ( F, q )
P.SetPosition( No, L*Nx> )
Bo.SetPosition( No, z*Nz> );   Fo.SetPosition( No, 0> )
Q.SetPosition( Bo, L*Bx> )
q'' = -k*q
z'' = -k*z
Input q = 0.5 rad, q' = 0 rad/s, z = 1 m, z' = 0 m/s, tFinal = 1 s, tStep = 0.5 s
Animate( N, No )
ODE() order
EOF2
"$mgc" order.mg 2>err.txt
check "order.mg compiles" test -x order
./order -q
check "no Output: order.1 is the default table of t and the states" test "$(sed -n 3p order.1)" = "%       t              q              z             q'             z'"
check "Animate(N, No): order.2 is B (a body first)" test "$(sed -n 3p order.2 | awk '{ print $3, $6, $14 }')" = "P_No_Bo[1] N_B[1,1] N_B[3,3]"
check "  ... order.3 is F (the frame other than N)" test "$(sed -n 3p order.3 | awk '{ print $3, $6 }')" = "P_No_Fo[1] N_F[1,1]"
check "  ... order.4 is P (declared before Q), a point: no matrix" test "$(sed -n 3p order.4)" = "%       t          P_No_P[1]      P_No_P[2]      P_No_P[3]"
check "  ... order.5 is Q" test "$(sed -n 3p order.5 | awk '{ print $3 }')" = "P_No_Q[1]"
check "  ... and nothing more" test ! -e order.6
check "  ... Q is L from Bo along Bx>: at t = 0, P_No_Q = (cos q, sin q cos q, z + sin q sin q)" awk 'NR == 6 {
    q = 0.5; exit !(($2 - cos(q))^2 + ($3 - sin(q)*cos(q))^2 + ($4 - 1 - sin(q)^2)^2 < 1e-12) }' order.5
check "Animate writes order.in" test -s order.in
check "  ... UNITS for a constant without a unit" grep -q '^Constant             k                    UNITS           |  2$' order.in

# --record without Animate
cat > rec.mg <<'EOF2'
Constant k = 4
Variable x''
x'' = -k*x
Input x = 10 cm, x' = 0 m/s, tFinal = 1
ODE() rec
EOF2
"$mgc" rec.mg 2>/dev/null && ./rec -q
check "no Animate: no rec.in" test ! -e rec.in
./rec -q --record
check "--record writes rec.in" grep -q '^Initial Value        x                    cm              |  10$' rec.in
exit $fail
