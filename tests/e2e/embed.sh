#!/bin/sh
# Embeddable output (issue 9): `mgc --no-main` writes orbit.c without main() and orbit.h,
# its documented C interface.  A separate C file links it, without libmgrt's main and without
# CVODE, integrates the orbit for 10 hours with its own fixed-step RK4 (1 s steps) through
# orbit_rhs, reads H and KePe through orbit_output, and finds them constant to 1e-9.
set -u
cp "$MGC_TOP/inputs/orbit.mg" .
"$MGC" --no-main orbit.mg || { echo "FAIL: mgc --no-main"; exit 1; }
[ -f orbit.c ] && [ -f orbit.h ] && [ ! -e orbit ] || { echo "FAIL: expected orbit.c and orbit.h only"; exit 1; }
grep -q "int main" orbit.c && { echo "FAIL: orbit.c has a main()"; exit 1; }
cat > host.c <<'C'
#include <math.h>
#include <stdio.h>
#include "orbit.h"

int main(void)
{
    double c[orbit_NCONST], y[orbit_NSTATE], col[orbit_NCOLS], k[4][orbit_NSTATE], tmp[orbit_NSTATE];
    if (orbit_init(c, y) != 0)
        return 1;
    orbit_output(0, y, c, col);
    double H0 = col[7], E0 = col[8], h = 1.0, t = 0;
    for (int step = 0; step < 36000; step++, t += h) {
        orbit_rhs(t, y, k[0], c);
        for (int i = 0; i < orbit_NSTATE; i++) tmp[i] = y[i] + h / 2 * k[0][i];
        orbit_rhs(t + h / 2, tmp, k[1], c);
        for (int i = 0; i < orbit_NSTATE; i++) tmp[i] = y[i] + h / 2 * k[1][i];
        orbit_rhs(t + h / 2, tmp, k[2], c);
        for (int i = 0; i < orbit_NSTATE; i++) tmp[i] = y[i] + h * k[2][i];
        orbit_rhs(t + h, tmp, k[3], c);
        for (int i = 0; i < orbit_NSTATE; i++) y[i] += h / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
    }
    orbit_output(t, y, c, col);
    double dH = fabs(col[7] - H0) / fabs(H0), dE = fabs(col[8] - E0) / fabs(E0);
    printf("%s: after 10 h r = %.6e m, theta = %.6f rad; H drift %.2e, KePe drift %.2e (limit 1e-9)\n",
           orbit_model()->name, y[0], y[1], dH, dE);
    return !(dH < 1e-9 && dE < 1e-9);
}
C
${CC:-cc} -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I"$MGC_TOP/runtime" -o host host.c orbit.c "$MGC_TOP/build/libmgrt.a" -lm \
    || { echo "FAIL: host.c does not compile or link without CVODE"; exit 1; }
./host
