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
[ $? -eq 0 ] || exit 1

# A model whose constant products are parameters (mg_k..., computed by NAME_derive): the
# double pendulum.  c[] has NAME_NCONST slots for them too; after c[g] is doubled and
# NAME_derive is called, the accelerations at rest (qA' = qB' = 0) are exactly twice those
# before: the parameters were recomputed.
sed "s/^ODE() *double_pendulum_kane/ODE() dp/" "$MGC_TOP/inputs/double_pendulum_kane.mg" > dp.mg
"$MGC" --no-main dp.mg || { echo "FAIL: mgc --no-main dp.mg"; exit 1; }
grep -q '^ \*   c\[[0-9]* \.\. [0-9]*\] = mg_k1 \.\. mg_k[0-9]*: products and sums of constants' dp.h \
    || { echo "FAIL: dp.h does not list the parameters"; exit 1; }
gi=$(sed -n 's/^ \*   c\[\([0-9]*\)\] = g$/\1/p' dp.h)
cat > host2.c <<'C'
#include <math.h>
#include <stdio.h>
#include "dp.h"

int main(void)
{
    double c[dp_NCONST], y[dp_NSTATE], a[dp_NSTATE], b[dp_NSTATE];
    if (dp_init(c, y) != 0 || !isfinite(c[dp_NCONST - 1]))
        return 1;
    y[2] = y[3] = 0;
    dp_rhs(0, y, a, c);
    c[G_INDEX] *= 2;
    if (dp_derive(c, y) != 0)
        return 1;
    y[2] = y[3] = 0;
    dp_rhs(0, y, b, c);
    double e = fabs(b[2] - 2 * a[2]) + fabs(b[3] - 2 * a[3]);
    printf("dp: %d constants and parameters; qA'' %.6e -> %.6e, qB'' %.6e -> %.6e with 2g (error %.1e)\n",
           dp_NCONST, a[2], b[2], a[3], b[3], e);
    return !(e <= 1e-12 * (fabs(a[2]) + fabs(a[3])) && fabs(a[2]) > 0);
}
C
${CC:-cc} -std=c11 -D_DEFAULT_SOURCE -DG_INDEX="$gi" -Wall -Wextra -Werror -I"$MGC_TOP/runtime" -o host2 host2.c dp.c "$MGC_TOP/build/libmgrt.a" -lm \
    || { echo "FAIL: host2.c does not compile"; exit 1; }
./host2
