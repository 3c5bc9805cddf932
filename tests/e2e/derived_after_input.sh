#!/bin/sh
# An expression constant of a constant computed at start: Constant wn = sqrt(k/m) with
# Input k = EvaluateToNumber(k0*(1 + x^2/L^2)).  The program computes the expression
# constants again after the Input values, so wn = sqrt(3.333.../2) = 1.290994 (it was 0, and
# the run failed), in the generated program and through mgc --no-main's NAME_init.
set -u
cat > etn.mg <<'MG'
Constant m = 2 kg, k0 = 3 N/m, L = 1.5 m
Constant k
Constant wn = sqrt(k/m)
Variable x''
Input x = 0.5 m, x' = 0 m/s
Input k = EvaluateToNumber( k0*(1 + x^2/L^2) )
x'' = -wn^2*x
Input tFinal = 1 s, tStep = 0.5 s
Output t s, x m, wn
ODE() etn
MG
"$MGC" etn.mg && ./etn -q --no-plot || { echo "FAIL: etn"; exit 1; }
tail -1 etn.1 | awk '{ w = sqrt(3 * (1 + 0.25 / 2.25) / 2); x = 0.5 * cos(w * $1); e = $2 - x; e = e < 0 ? -e : e; d = $3 - w; d = d < 0 ? -d : d
    printf "t = %s: wn = %s (%.6f), x = %s (%.6e)\n", $1, $3, w, $2, x; exit !(d < 1e-6 && e < 1e-6) }' || exit 1
"$MGC" --no-main -o etnlib etn.mg || { echo "FAIL: --no-main"; exit 1; }
cat > host.c <<'C'
#include <math.h>
#include <stdio.h>
#include "etnlib.h"
int main(void)
{
    double c[etnlib_NCONST], y[etnlib_NSTATE];
    if (etnlib_init(c, y) != 0)
        return 1;
    double dy[etnlib_NSTATE];
    etnlib_rhs(0, y, dy, c);
    double w = sqrt(3 * (1 + 0.25 / 2.25) / 2);
    printf("etnlib_init: x'' = %.9f (expected %.9f)\n", dy[1], -w * w * 0.5);
    return !(fabs(dy[1] + w * w * 0.5) < 1e-12);
}
C
${CC:-cc} -std=c11 -Wall -Wextra -Werror -I"$MGC_TOP/runtime" -o host host.c etnlib.c "$MGC_TOP/build/libmgrt.a" -lm && ./host
