/* tests/e2e/lib/bicycle_fd.c - the linearization of inputs/whipple_bicycle.mg by central finite
 * differences of its right-hand side, against the published linear equations of the benchmark
 * (Meijaard et al. 2007), without any linearization in mgc.
 *
 *   cc bicycle_fd.c whipple_bicycle.c libmgrt.a -lm     (whipple_bicycle.c from mgc --no-main)
 *   ./bicycle_fd tests/data/bicycle_reference.dat TOL_A TOL_EIG
 *
 * At each speed v of the reference file, about the upright straight run (every coordinate 0,
 * lean and steer rates 0, thetaR' = -v/rR; the pitch thetaB = 0 puts the front wheel on the
 * ground there, which is checked), the 4x4 state matrix of [phi, delta, phi', delta'] is
 * d(dy)/dy by central differences with Richardson extrapolation (steps h and h/2), so that its
 * error is O(h^4) plus rounding.  The other states do not enter at first order: x, y, psi and
 * the wheel angles are ignorable, and the pitch and the wheel rate are even functions of the
 * lean/steer states by the bicycle's symmetry.
 *
 * Checked: every entry against A(v) = [0, I; -M^-1 (g K0 + v^2 K2), -M^-1 v C1] of the file's
 * published matrices (largest absolute difference <= TOL_A times the largest entry of A(v)), and
 * the eigenvalues against the file's (each reference eigenvalue's nearest one within TOL_EIG,
 * no two matched to one).  The eigenvalues of the finite-difference matrix are the roots of its
 * characteristic polynomial (Faddeev-LeVerrier, then Durand-Kerner and Newton), a method
 * independent of the reference file's LAPACK.  At the 'maxre' speeds the largest real part is
 * compared too (within TOL_EIG) and must have the file's sign: the weave and capsize speeds
 * lie between those speeds.  Prints one line per speed; exit 0 when all pass. */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "whipple_bicycle.h"

#define NS whipple_bicycle_NSTATE
#define MAXV 16

static double c[whipple_bicycle_NCONST];

static int state_index(const char *name)
{
    const mgrt_model *m = whipple_bicycle_model();
    for (int i = 0; i < m->nstate; i++)
        if (strcmp(m->states[i].name, name) == 0)
            return i;
    fprintf(stderr, "bicycle_fd: the model has no state '%s'\n", name);
    exit(2);
}

static int const_index(const char *name)
{
    const mgrt_model *m = whipple_bicycle_model();
    for (int i = 0; i < m->nconst; i++)
        if (strcmp(m->consts[i].name, name) == 0)
            return i;
    fprintf(stderr, "bicycle_fd: the model has no constant '%s'\n", name);
    exit(2);
}

static int column_index(const char *name)
{
    const mgrt_list *l = &whipple_bicycle_model()->lists[0];
    for (int i = 0; i < l->ncol; i++)
        if (strcmp(l->names[i], name) == 0)
            return l->first + i;
    fprintf(stderr, "bicycle_fd: the Output list has no column '%s'\n", name);
    exit(2);
}

static void rhs(const double *y, double *dy)
{
    if (whipple_bicycle_rhs(0, y, dy, c) != 0) {
        fprintf(stderr, "bicycle_fd: the right-hand side failed\n");
        exit(1);
    }
    for (int i = 0; i < NS; i++)
        if (!isfinite(dy[i])) {
            fprintf(stderr, "bicycle_fd: dy[%d] is not finite\n", i);
            exit(1);
        }
}

/* the roots of z^4 + a[3] z^3 + a[2] z^2 + a[1] z + a[0] */
static void quartic_roots(const double a[4], double complex z[4])
{
    double rad = 1;
    for (int k = 0; k < 4; k++)
        rad = fmax(rad, 1 + fabs(a[k]));
    for (int k = 0; k < 4; k++)
        z[k] = rad * cpow(0.4 + 0.9 * I, k);
    for (int it = 0; it < 2000; it++) {
        double change = 0;
        for (int k = 0; k < 4; k++) {
            double complex p = (((z[k] + a[3]) * z[k] + a[2]) * z[k] + a[1]) * z[k] + a[0], q = 1;
            for (int j = 0; j < 4; j++)
                if (j != k)
                    q *= z[k] - z[j];
            double complex dz = p / q;
            z[k] -= dz;
            change = fmax(change, cabs(dz) / (1 + cabs(z[k])));
        }
        if (change < 1e-16)
            break;
    }
    for (int k = 0; k < 4; k++)     /* polish: Newton on the polynomial itself */
        for (int it = 0; it < 3; it++) {
            double complex p = (((z[k] + a[3]) * z[k] + a[2]) * z[k] + a[1]) * z[k] + a[0];
            double complex dp = ((4 * z[k] + 3 * a[3]) * z[k] + 2 * a[2]) * z[k] + a[1];
            if (cabs(dp) > 0)
                z[k] -= p / dp;
        }
}

/* the eigenvalues of a 4x4 matrix A (row-major): Faddeev-LeVerrier for the characteristic
 * polynomial det(zI - A) = z^4 + a3 z^3 + a2 z^2 + a1 z + a0 */
static void eig4(const double A[16], double complex z[4])
{
    double Mk[16], AM[16], a[4];
    memset(Mk, 0, sizeof Mk);
    for (int i = 0; i < 4; i++)
        Mk[i * 5] = 1;                                   /* M1 = I */
    for (int k = 1; k <= 4; k++) {
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                double s = 0;
                for (int l = 0; l < 4; l++)
                    s += A[i * 4 + l] * Mk[l * 4 + j];
                AM[i * 4 + j] = s;
            }
        double tr = 0;
        for (int i = 0; i < 4; i++)
            tr += AM[i * 5];
        double ck = -tr / k;                             /* coefficient of z^(4-k) */
        a[4 - k] = ck;
        for (int i = 0; i < 16; i++)
            Mk[i] = AM[i] + (i % 5 == 0 ? ck : 0);
    }
    quartic_roots(a, z);
}

/* the published state matrix A(v) */
static void published(double v, double g, const double *M, const double *C1, const double *K0,
                      const double *K2, double A[16])
{
    double det = M[0] * M[3] - M[1] * M[2];
    double Mi[4] = {M[3] / det, -M[1] / det, -M[2] / det, M[0] / det};
    memset(A, 0, 16 * sizeof *A);
    A[0 * 4 + 2] = A[1 * 4 + 3] = 1;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
            double k = 0, d = 0;
            for (int l = 0; l < 2; l++) {
                k += Mi[i * 2 + l] * (g * K0[l * 2 + j] + v * v * K2[l * 2 + j]);
                d += Mi[i * 2 + l] * v * C1[l * 2 + j];
            }
            A[(2 + i) * 4 + j] = -k;
            A[(2 + i) * 4 + 2 + j] = -d;
        }
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: bicycle_fd REFERENCE TOL_A TOL_EIG\n");
        return 2;
    }
    double tolA = atof(argv[2]), tolE = atof(argv[3]);
    FILE *f = fopen(argv[1], "r");
    if (!f) {
        perror(argv[1]);
        return 2;
    }
    double M[4], C1[4], K0[4], K2[4], g = NAN;
    double ev[MAXV], ere[MAXV][4], eim[MAXV][4], mv[MAXV], mre[MAXV];
    int ne[MAXV] = {0}, nv = 0, nm = 0, have = 0;
    char line[512], key[16];
    while (fgets(line, sizeof line, f)) {
        double x[4];
        if (line[0] == '#' || sscanf(line, "%15s", key) != 1)
            continue;
        double *dst = !strcmp(key, "M") ? M : !strcmp(key, "C1") ? C1 : !strcmp(key, "K0") ? K0 : !strcmp(key, "K2") ? K2 : NULL;
        if (dst && sscanf(line, "%*s %lf %lf %lf %lf", &x[0], &x[1], &x[2], &x[3]) == 4) {
            memcpy(dst, x, sizeof x);
            have++;
        } else if (!strcmp(key, "g"))
            sscanf(line, "%*s %lf", &g);
        else if (!strcmp(key, "eig") && sscanf(line, "%*s %lf %lf %lf", &x[0], &x[1], &x[2]) == 3) {
            int k = 0;
            while (k < nv && ev[k] != x[0])
                k++;
            if (k == nv) {
                if (nv == MAXV)
                    return 2;
                ev[nv++] = x[0];
            }
            if (ne[k] == 4)
                return 2;
            ere[k][ne[k]] = x[1];
            eim[k][ne[k]++] = x[2];
        } else if (!strcmp(key, "maxre") && sscanf(line, "%*s %lf %lf", &x[0], &x[1]) == 2 && nm < MAXV) {
            mv[nm] = x[0];
            mre[nm++] = x[1];
        }
    }
    fclose(f);
    if (have != 4 || !isfinite(g) || nv == 0 || nm == 0) {
        fprintf(stderr, "bicycle_fd: %s lacks the matrices, g, eig or maxre lines\n", argv[1]);
        return 2;
    }

    double y0[NS];
    if (whipple_bicycle_init(c, y0) != 0)
        return 1;
    int iphi = state_index("phi"), idel = state_index("delta"), iphid = state_index("phi'");
    int ideld = state_index("delta'"), iwr = state_index("thetaR'");
    int ilin[4] = {iphi, idel, iphid, ideld};
    double rR = c[const_index("rR")], gm = c[const_index("g")];
    int ih = column_index("FrontHeight");
    if (gm != g) {
        fprintf(stderr, "bicycle_fd: the model's g = %.17g, the reference's %.17g\n", gm, g);
        return 1;
    }
    const double h = 3e-4;
    int fail = 0;
    double worstA = 0, worstE = 0;
    for (int s = 0; s < nv + nm; s++) {
        double v = s < nv ? ev[s] : mv[s - nv];
        double y[NS], dyp[NS], dym[NS], Afd[16], Apub[16], col[whipple_bicycle_NCOLS];
        for (int i = 0; i < NS; i++)
            y[i] = 0;
        y[iwr] = -v / rR;
        whipple_bicycle_output(0, y, c, col);
        if (!(fabs(col[ih]) <= 1e-15)) {
            printf("v = %g: the front contact height is %.3e at the upright state\n", v, col[ih]);
            fail = 1;
        }
        for (int j = 0; j < 4; j++) {
            double D[2][4];
            for (int r = 0; r < 2; r++) {
                double hr = h / (r + 1);
                double yp[NS], ym[NS];
                memcpy(yp, y, sizeof y);
                memcpy(ym, y, sizeof y);
                yp[ilin[j]] += hr;
                ym[ilin[j]] -= hr;
                rhs(yp, dyp);
                rhs(ym, dym);
                for (int i = 0; i < 4; i++)
                    D[r][i] = (dyp[ilin[i]] - dym[ilin[i]]) / (2 * hr);
            }
            for (int i = 0; i < 4; i++)
                Afd[i * 4 + j] = (4 * D[1][i] - D[0][i]) / 3;
        }
        published(v, g, M, C1, K0, K2, Apub);
        double big = 0, dA = 0;
        for (int i = 0; i < 16; i++) {
            big = fmax(big, fabs(Apub[i]));
            dA = fmax(dA, fabs(Afd[i] - Apub[i]));
        }
        double relA = dA / big;
        worstA = fmax(worstA, relA);
        if (!(relA <= tolA))
            fail = 1;
        double complex z[4];
        eig4(Afd, z);
        if (s < nv) {
            int used[4] = {0}, bad = 0;
            double dE = 0;
            printf("v = %g m/s: A entries within %.1e of the largest (%.3g); eigenvalues", v, relA, big);
            for (int k = 0; k < ne[s]; k++) {
                double complex ref = ere[s][k] + eim[s][k] * I;
                int best = -1;
                for (int j = 0; j < 4; j++)
                    if (best < 0 || cabs(z[j] - ref) < cabs(z[best] - ref))
                        best = j;
                if (used[best]++)
                    bad = 1;
                dE = fmax(dE, cabs(z[best] - ref));
                printf(" %.10f%+.10fi", creal(z[best]), cimag(z[best]));
            }
            printf(": within %.1e of the published matrices'%s\n", dE, bad || ne[s] != 4 ? " (MATCHING FAILED)" : "");
            worstE = fmax(worstE, dE);
            if (bad || ne[s] != 4 || !(dE <= tolE))
                fail = 1;
        } else {
            double re = -INFINITY;
            for (int j = 0; j < 4; j++)
                re = fmax(re, creal(z[j]));
            double ref = mre[s - nv], d = fabs(re - ref);
            int same_sign = (re > 0) == (ref > 0);
            printf("v = %g m/s: A entries within %.1e; largest real part %.10e, published %.10e (difference %.1e)%s\n",
                   v, relA, re, ref, d, same_sign ? "" : " WRONG SIGN");
            worstE = fmax(worstE, d);
            if (!same_sign || !(d <= tolE))
                fail = 1;
        }
    }
    printf("largest difference: A entries %.1e of the largest entry (tolerance %.1e), eigenvalues %.1e (tolerance %.1e)\n",
           worstA, tolA, worstE, tolE);
    return fail;
}
