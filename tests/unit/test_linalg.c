/* tests/unit/test_linalg.c - numeric/linalg.c (GetEigen, the numeric GetInverse, the
 * determinant of language.md 0.9, by LAPACK) against closed forms:
 *   - a two-mass, three-spring chain: the natural frequencies of det(K - w^2 M) = 0 in closed
 *     form, to 1e-12, from M^-1 K (not symmetric: dgeev), from M^-1/2 K M^-1/2 (symmetric:
 *     dsyev) and as the complex pairs +-i w of the state matrix [0, I; -M^-1 K, 0]; the mode
 *     shapes;
 *   - an inertia matrix R diag(I1, I2, I3) R^T in a rotated basis: the principal moments as in
 *     the body basis (rotation-invariant), orthonormal axes equal to R's columns up to sign, the
 *     sign rule; the axisymmetric case I1 = I2 (a repeated moment);
 *   - a non-symmetric matrix P B P^-1 with the complex pair -1/2 +- 2i and the real -1/2: the
 *     pair and the real eigenvalue ordered by imaginary part because their real parts agree;
 *   - the ordering rule on block-diagonal matrices; a defective eigenvalue (a Jordan block);
 *   - the LU inverse: the 5x5 Pascal matrix (integer inverse), a badly scaled matrix that
 *     equilibration makes well conditioned, an ill-conditioned but regular one, singular ones
 *     (`the matrix is singular`), and the determinant.
 * Prints each case and the figures; exits 1 on any failure. */
#include "linalg.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int n_checks, n_failed;

static void check(int ok, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void check(int ok, const char *fmt, ...)
{
    n_checks++;
    va_list ap;
    va_start(ap, fmt);
    fputs(ok ? "ok   " : "FAIL ", stdout);
    vprintf(fmt, ap);
    putchar('\n');
    va_end(ap);
    if (!ok)
        n_failed++;
}

enum { NMAX = 8 };

/* max_k |A v_k - l_k v_k| / max|l| over the columns v_k of V (real eigenvalues) */
static double eig_residual(int n, const double *A, const double *re, const double *V)
{
    double worst = 0, big = 0;
    for (int k = 0; k < n; k++)
        big = fmax(big, fabs(re[k]));
    for (int k = 0; k < n; k++)
        for (int i = 0; i < n; i++) {
            double s = -re[k] * V[i * n + k];
            for (int j = 0; j < n; j++)
                s += A[i * n + j] * V[j * n + k];
            worst = fmax(worst, fabs(s));
        }
    return worst / (big > 0 ? big : 1);
}

/* max |V^T V - I| */
static double orthonormality(int n, const double *V)
{
    double worst = 0;
    for (int a = 0; a < n; a++)
        for (int b = 0; b < n; b++) {
            double s = 0;
            for (int i = 0; i < n; i++)
                s += V[i * n + a] * V[i * n + b];
            worst = fmax(worst, fabs(s - (a == b)));
        }
    return worst;
}

/* every column a unit vector whose element of largest magnitude is positive */
static int sign_rule(int n, const double *V)
{
    for (int k = 0; k < n; k++) {
        double big = 0, norm = 0;
        int at = 0;
        for (int i = 0; i < n; i++) {
            norm += V[i * n + k] * V[i * n + k];
            if (fabs(V[i * n + k]) > big * (1 + 1e-9))
                big = fabs(V[i * n + k]), at = i;
        }
        if (!(V[at * n + k] > 0) || fabs(norm - 1) > 1e-14)
            return 0;
    }
    return 1;
}

/* {==== a two-mass, three-spring chain: wall - k1 - m1 - k2 - m2 - k3 - wall ==== */
static void test_chain(void)
{
    const double m1 = 2, m2 = 0.5, k1 = 100, k2 = 40, k3 = 250;   /* kg, N/m */
    /* m1 m2 w^4 - (m1 (k2 + k3) + m2 (k1 + k2)) w^2 + (k1 k2 + k2 k3 + k1 k3) = 0 */
    double a = m1 * m2, b = -(m1 * (k2 + k3) + m2 * (k1 + k2)), c = k1 * k2 + k2 * k3 + k1 * k3;
    double big = (-b + sqrt(b * b - 4 * a * c)) / (2 * a), small = c / (a * big);   /* w^2, no cancellation */
    double w[2] = {sqrt(small), sqrt(big)};
    double MK[4] = {(k1 + k2) / m1, -k2 / m1, -k2 / m2, (k2 + k3) / m2};
    double re[NMAX], im[NMAX], V[NMAX * NMAX];
    int real;
    int st = mgnum_eigen(2, MK, re, im, &real, V);
    double e = fmax(fabs(sqrt(re[0]) - w[0]) / w[0], fabs(sqrt(re[1]) - w[1]) / w[1]);
    check(st == MGNUM_OK && real && e < 1e-12,
          "chain, M^-1 K (dgeev): w = %.15g, %.15g rad/s (closed form %.15g, %.15g), relative error %.1e (< 1e-12)",
          sqrt(re[0]), sqrt(re[1]), w[0], w[1], e);
    check(eig_residual(2, MK, re, V) < 1e-14 && sign_rule(2, V),
          "chain: the mode shapes are unit eigenvectors, largest element positive (|A v - l v| / l = %.1e)",
          eig_residual(2, MK, re, V));
    /* mode k: m1 moves with (k1 + k2 - m1 w^2) x1 = k2 x2, so x2 / x1 = (k1 + k2 - m1 w^2) / k2 */
    double r0 = (k1 + k2 - m1 * small) / k2, r1 = (k1 + k2 - m1 * big) / k2;
    check(fabs(V[2] / V[0] - r0) < 1e-12 * fabs(r0) && fabs(V[3] / V[1] - r1) < 1e-12 * fabs(r1),
          "chain: mode shapes x2/x1 = %.12g (in phase), %.12g (opposed), as (k1 + k2 - m1 w^2) / k2", V[2] / V[0], V[3] / V[1]);

    double S[4] = {(k1 + k2) / m1, -k2 / sqrt(m1 * m2), -k2 / sqrt(m1 * m2), (k2 + k3) / m2};
    st = mgnum_eigen(2, S, re, im, &real, V);
    e = fmax(fabs(sqrt(re[0]) - w[0]) / w[0], fabs(sqrt(re[1]) - w[1]) / w[1]);
    check(st == MGNUM_OK && real && e < 1e-12 && orthonormality(2, V) < 1e-15,
          "chain, M^-1/2 K M^-1/2 (symmetric, dsyev): relative error %.1e, |V^T V - I| = %.1e", e, orthonormality(2, V));

    /* the state matrix [0, I; -M^-1 K, 0]: eigenvalues +-i w1, +-i w2 */
    double A[16] = {0, 0, 1, 0, 0, 0, 0, 1, -MK[0], -MK[1], 0, 0, -MK[2], -MK[3], 0, 0};
    st = mgnum_eigen(4, A, re, im, &real, NULL);
    double want[4] = {-w[1], -w[0], w[0], w[1]}, ei = 0, er = 0;
    for (int k = 0; k < 4; k++) {
        ei = fmax(ei, fabs(im[k] - want[k]) / w[0]);
        er = fmax(er, fabs(re[k]));
    }
    check(st == MGNUM_OK && !real && ei < 1e-12 && er < 1e-12 * w[1],
          "chain, state matrix: -i w2, -i w1, +i w1, +i w2 in that order (imaginary parts to %.1e, real parts %.1e)", ei, er);
    st = mgnum_eigen(4, A, re, im, &real, V);
    check(st == MGNUM_COMPLEX_VECTORS, "chain, state matrix: eigenvectors of complex eigenvalues refused (status %d)", st);
}
/* }==== */

/* {==== an inertia matrix in a rotated basis ==== */
/* R = Rx(a) Ry(b) Rz(c): a body-XYZ rotation */
static void rotation(double a, double b, double c, double *R)
{
    double ca = cos(a), sa = sin(a), cb = cos(b), sb = sin(b), cc = cos(c), sc = sin(c);
    double Rx[9] = {1, 0, 0, 0, ca, -sa, 0, sa, ca}, Ry[9] = {cb, 0, sb, 0, 1, 0, -sb, 0, cb};
    double Rz[9] = {cc, -sc, 0, sc, cc, 0, 0, 0, 1}, T[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            T[i * 3 + j] = 0;
            for (int k = 0; k < 3; k++)
                T[i * 3 + j] += Rx[i * 3 + k] * Ry[k * 3 + j];
        }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            R[i * 3 + j] = 0;
            for (int k = 0; k < 3; k++)
                R[i * 3 + j] += T[i * 3 + k] * Rz[k * 3 + j];
        }
}

/* I = R diag(d) R^T, made exactly symmetric from its lower triangle */
static void inertia(const double *R, const double *d, double *I)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j <= i; j++) {
            double s = 0;
            for (int k = 0; k < 3; k++)
                s += R[i * 3 + k] * d[k] * R[j * 3 + k];
            I[i * 3 + j] = I[j * 3 + i] = s;
        }
}

static void test_inertia(void)
{
    double R[9], I[9], re[3], im[3], V[9];
    int real;
    rotation(0.3, -0.7, 1.1, R);
    const double d[3] = {0.25, 1.5, 4.0};         /* kg*m^2 */
    inertia(R, d, I);
    int st = mgnum_eigen(3, I, re, im, &real, V);
    double e = 0, axis = 0;
    for (int k = 0; k < 3; k++) {
        e = fmax(e, fabs(re[k] - d[k]) / d[2]);
        double dot = 0;                           /* |V_k . R_k| = 1: the same axis */
        for (int i = 0; i < 3; i++)
            dot += V[i * 3 + k] * R[i * 3 + k];
        axis = fmax(axis, fabs(fabs(dot) - 1));
    }
    check(st == MGNUM_OK && real && e < 1e-14,
          "inertia R diag(0.25, 1.5, 4) R^T: principal moments %.15g, %.15g, %.15g kg m^2 (error %.1e of the largest)",
          re[0], re[1], re[2], e);
    check(orthonormality(3, V) < 1e-14 && axis < 1e-14 && sign_rule(3, V),
          "inertia: orthonormal axes (|V^T V - I| = %.1e) along R's columns (|1 - |v.r|| = %.1e), largest element positive",
          orthonormality(3, V), axis);
    double Rb[9], Ib[9], re2[3], V2[9];
    rotation(-1.2, 0.4, 2.5, Rb);
    inertia(Rb, d, Ib);
    mgnum_eigen(3, Ib, re2, im, &real, V2);
    check(fabs(re2[0] - re[0]) < 1e-14 * d[2] && fabs(re2[1] - re[1]) < 1e-14 * d[2] && fabs(re2[2] - re[2]) < 1e-14 * d[2],
          "inertia in another basis: the same principal moments (rotation-invariant)");

    const double ax[3] = {2.0, 2.0, 0.5};         /* axisymmetric: a repeated moment */
    inertia(R, ax, I);
    st = mgnum_eigen(3, I, re, im, &real, V);
    double dot = 0;
    for (int i = 0; i < 3; i++)
        dot += V[i * 3 + 0] * R[i * 3 + 2];
    check(st == MGNUM_OK && fabs(re[0] - 0.5) < 1e-14 && fabs(re[1] - 2) < 1e-14 && fabs(re[2] - 2) < 1e-14 &&
              fabs(fabs(dot) - 1) < 1e-14,
          "axisymmetric inertia (2, 2, 0.5): 0.5 along the symmetry axis, then 2 twice (%.15g, %.15g, %.15g)", re[0], re[1], re[2]);
    check(orthonormality(3, V) < 1e-14 && eig_residual(3, I, re, V) < 1e-14 && sign_rule(3, V),
          "axisymmetric inertia: the repeated moment's axes orthonormal too (|V^T V - I| = %.1e, |I v - l v| = %.1e)",
          orthonormality(3, V), eig_residual(3, I, re, V));

    double T[4] = {2, 1, 1, 2};
    st = mgnum_eigen(2, T, re, im, &real, V);
    double h = sqrt(0.5);
    check(st == MGNUM_OK && re[0] == 1 + 0 * re[0] && fabs(re[0] - 1) < 1e-15 && fabs(re[1] - 3) < 1e-15 &&
              fabs(V[0] - h) < 1e-15 && fabs(V[2] + h) < 1e-15 && fabs(V[1] - h) < 1e-15 && fabs(V[3] - h) < 1e-15,
          "[2, 1; 1, 2]: 1 with (1, -1)/sqrt(2), 3 with (1, 1)/sqrt(2) (equal magnitudes: the first element is made positive)");
}
/* }==== */

/* {==== non-symmetric matrices, the order, a defective eigenvalue ==== */
static void matmul3(const double *A, const double *B, double *C)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            C[i * 3 + j] = 0;
            for (int k = 0; k < 3; k++)
                C[i * 3 + j] += A[i * 3 + k] * B[k * 3 + j];
        }
}

static void test_nonsymmetric(void)
{
    /* P B P^-1, B = [-1/2, -2, 0; 2, -1/2, 0; 0, 0, -1/2]: exact in doubles */
    const double P[9] = {1, 2, 0, 0, 1, 0, 0, 3, 1}, Pinv[9] = {1, -2, 0, 0, 1, 0, 0, -3, 1};
    const double B[9] = {-0.5, -2, 0, 2, -0.5, 0, 0, 0, -0.5};
    double T[9], A[9], re[3], im[3], V[9];
    int real;
    matmul3(P, B, T);
    matmul3(T, Pinv, A);
    int st = mgnum_eigen(3, A, re, im, &real, NULL);
    check(st == MGNUM_OK && !real && fabs(re[0] + 0.5) < 1e-14 && fabs(im[0] + 2) < 1e-14 && fabs(re[1] + 0.5) < 1e-14 &&
              im[1] == 0 && fabs(re[2] + 0.5) < 1e-14 && fabs(im[2] - 2) < 1e-14 && re[0] == re[2],
          "P B P^-1: (%.17g, %.17g), (%.17g, 0), (%.17g, %.17g): equal real parts ordered by imaginary part", re[0], im[0], re[1],
          re[2], im[2]);
    st = mgnum_eigen(3, A, re, im, &real, V);
    check(st == MGNUM_COMPLEX_VECTORS && re[1] + 0.5 < 1e-14, "P B P^-1 with V: MGNUM_COMPLEX_VECTORS, the eigenvalues still given");

    /* block-diagonal: 1 +- i, 2, -1 +- 3i, 1 */
    double D[36] = {0};
    D[0 * 6 + 0] = 1, D[0 * 6 + 1] = -1, D[1 * 6 + 0] = 1, D[1 * 6 + 1] = 1;
    D[2 * 6 + 2] = 2;
    D[3 * 6 + 3] = -1, D[3 * 6 + 4] = -3, D[4 * 6 + 3] = 3, D[4 * 6 + 4] = -1;
    D[5 * 6 + 5] = 1;
    double r6[6], i6[6];
    st = mgnum_eigen(6, D, r6, i6, &real, NULL);
    const double wr[6] = {-1, -1, 1, 1, 1, 2}, wi[6] = {-3, 3, -1, 0, 1, 0};
    double err = 0;
    for (int k = 0; k < 6; k++)
        err = fmax(err, fabs(r6[k] - wr[k]) + fabs(i6[k] - wi[k]));
    check(st == MGNUM_OK && err < 1e-14, "order: -1-3i, -1+3i, 1-i, 1, 1+i, 2 (error %.1e)", err);
    /* real parts 1e-9 apart are not equal: 1 +- 5i, then (1 + 1e-9) +- 5i */
    double E[16] = {0};
    E[0] = 1 + 1e-9, E[1] = -5, E[4] = 5, E[5] = 1 + 1e-9;
    E[10] = 1, E[11] = -5, E[14] = 5, E[15] = 1;
    double r4[4], i4[4];
    mgnum_eigen(4, E, r4, i4, &real, NULL);
    check(fabs(r4[0] - 1) < 1e-14 && i4[0] < 0 && fabs(r4[1] - 1) < 1e-14 && i4[1] > 0 && r4[2] > 1 + 5e-10 && i4[2] < 0 &&
              r4[3] > 1 + 5e-10 && i4[3] > 0,
          "order: real parts 1e-9 apart are distinct (above 1e-12 of the largest |l|): 1-5i, 1+5i, then 1+1e-9 -+ 5i");
    /* an upper triangular matrix: its diagonal, sorted, repeated values kept */
    double U[16] = {3, 1, 4, 1, 0, -1, 5, 9, 0, 0, 2, 6, 0, 0, 0, -1};
    double V4[16];
    mgnum_eigen(4, U, r4, i4, &real, V4);
    check(real && r4[0] == -1 && r4[1] == -1 && r4[2] == 2 && r4[3] == 3 && eig_residual(4, U, r4, V4) < 1e-14 && sign_rule(4, V4),
          "upper triangular (3, -1, 2, -1 on the diagonal): -1, -1, 2, 3, exact, with unit eigenvectors");

    /* a Jordan block: 2 twice, one eigenvector */
    double J[4] = {2, 1, 0, 2};
    double r2[2], i2[2], V2[4];
    st = mgnum_eigen(2, J, r2, i2, &real, V2);
    check(st == MGNUM_OK && real && r2[0] == 2 && r2[1] == 2 && fabs(V2[0] - 1) < 1e-15 && fabs(V2[1] - 1) < 1e-15 &&
              fabs(V2[2]) < 1e-15 && fabs(V2[3]) < 1e-15,
          "Jordan block [2, 1; 0, 2]: 2, 2, both eigenvectors (1, 0) (defective: one direction)");
    /* the same, not triangular: [3, 1; -1, 1] = 2 I + nilpotent; LAPACK's eigenvalues of a defective
     * eigenvalue carry errors of order sqrt(eps) */
    double K[4] = {3, 1, -1, 1};
    st = mgnum_eigen(2, K, r2, i2, &real, V2);
    check(st == MGNUM_OK && fabs(r2[0] - 2) < 1e-7 && fabs(r2[1] - 2) < 1e-7 && fabs(i2[0]) < 1e-7 && fabs(i2[1]) < 1e-7,
          "defective [3, 1; -1, 1]: (%.17g, %.3g), (%.17g, %.3g): 2 twice to sqrt(eps) (%s)", r2[0], i2[0], r2[1], i2[1],
          real ? "real" : "a close complex pair");

    double bad[4] = {1, NAN, 0, 1};
    check(mgnum_eigen(2, bad, r2, i2, &real, NULL) == MGNUM_NOT_FINITE, "NaN element: MGNUM_NOT_FINITE");
    double one = -7;
    st = mgnum_eigen(1, &one, r2, i2, &real, V2);
    check(st == MGNUM_OK && r2[0] == -7 && i2[0] == 0 && V2[0] == 1, "1x1: -7, eigenvector 1");
}
/* }==== */

/* {==== inverse and determinant ==== */
static double binom(int n, int k)
{
    double r = 1;
    for (int i = 1; i <= k; i++)
        r = r * (n - k + i) / i;
    return r;
}

/* max |A B - I| */
static double inverse_error(int n, const double *A, const double *B)
{
    double worst = 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double s = 0;
            for (int k = 0; k < n; k++)
                s += A[i * n + k] * B[k * n + j];
            worst = fmax(worst, fabs(s - (i == j)));
        }
    return worst;
}

static void test_inverse(void)
{
    /* the Pascal matrix P_ij = C(i + j, i) = L L^T (L_ij = C(i, j)); P^-1 = L^-T L^-1, (L^-1)_ij = (-1)^(i+j) C(i, j) */
    enum { N = 5 };
    double P[N * N], W[N * N], inv[N * N], rc;
    for (int i = 0; i < N; i++)
        for (int j = 0; j < N; j++)
            P[i * N + j] = binom(i + j, i);
    for (int i = 0; i < N; i++)
        for (int j = 0; j < N; j++) {
            double s = 0;
            for (int k = 0; k < N; k++)
                if (k >= i && k >= j)
                    s += ((i + k) % 2 ? -1 : 1) * binom(k, i) * ((j + k) % 2 ? -1 : 1) * binom(k, j);
            W[i * N + j] = s;
        }
    int st = mgnum_inverse(N, P, inv, &rc);
    double e = 0;
    for (int k = 0; k < N * N; k++)
        e = fmax(e, fabs(inv[k] - W[k]) / fabs(W[k]));
    check(st == MGNUM_OK && e < 1e-10, "5x5 Pascal matrix: the integer inverse to %.1e relative (rcond %.2e)", e, rc);
    double det = 0;
    st = mgnum_det(N, P, &det);
    check(st == MGNUM_OK && fabs(det - 1) < 1e-10, "5x5 Pascal matrix: determinant %.15g (1)", det);
    memcpy(W, P, sizeof P);
    st = mgnum_inverse(N, W, W, NULL);
    check(st == MGNUM_OK && inverse_error(N, P, W) < 1e-10, "the inverse in place (|P P^-1 - I| = %.1e)", inverse_error(N, P, W));

    /* badly scaled rows and columns (units of 1e-6 and 1e6): equilibration makes it easy */
    double S[9] = {4, 1, 2, 1, 5, 1, 2, 1, 6}, s[3] = {1e-6, 1, 1e6}, A[9], Ai[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            A[i * 3 + j] = s[i] * S[i * 3 + j] * s[j];
    st = mgnum_inverse(3, A, Ai, &rc);
    double worst = 0;              /* (D S D)^-1 = D^-1 S^-1 D^-1: compare scaled back */
    double Si[9];
    mgnum_inverse(3, S, Si, NULL);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            worst = fmax(worst, fabs(Ai[i * 3 + j] * s[i] * s[j] - Si[i * 3 + j]) / fabs(Si[i * 3 + j]));
    check(st == MGNUM_OK && worst < 1e-14 && rc > 0.01,
          "scaled 1e-6 .. 1e6 (condition 1e24 unscaled): inverted, equilibrated rcond %.2f, error %.1e", rc, worst);

    /* ill-conditioned but regular: [1, 1; 1, 1 + 1e-8], inverse 1e8 [1 + 1e-8, -1; -1, 1] */
    double H[4] = {1, 1, 1, 1 + 1e-8}, Hi[4];
    st = mgnum_inverse(2, H, Hi, &rc);
    double d8 = H[3] - 1;          /* the 1e-8 that doubles hold */
    check(st == MGNUM_OK && fabs(Hi[0] - H[3] / d8) < 1e-7 * Hi[0] && fabs(Hi[1] + 1 / d8) < 1e-7 / d8,
          "[1, 1; 1, 1 + 1e-8]: regular (rcond %.1e above %.0e), inverse to 1e-7 relative", rc, MGNUM_SINGULAR_RCOND);

    /* singular */
    double Z[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9}, out[9] = {0};
    st = mgnum_inverse(3, Z, out, &rc);
    check(st == MGNUM_SINGULAR && out[0] == 0, "[1, 2, 3; 4, 5, 6; 7, 8, 9]: singular (rcond %.1e), the output untouched", rc);
    st = mgnum_det(3, Z, &det);
    check(st == MGNUM_OK && fabs(det) < 1e-14, "... its determinant %.1e (0 to rounding)", det);
    /* rank 4 of decimal fractions: row 5 = 0.1 row 1 + 0.3 row 2 - 0.7 row 4, rounded */
    double R5[25] = {0.3, 0.7, 1.1, 0.2, 0.9, 0.4, 0.6, 0.1, 0.8, 0.3, 0.5, 0.2, 0.9, 0.7, 0.1, 0.8, 0.3, 0.4, 0.6, 0.2};
    for (int j = 0; j < 5; j++)
        R5[20 + j] = 0.1 * R5[j] + 0.3 * R5[5 + j] - 0.7 * R5[15 + j];
    st = mgnum_inverse(5, R5, out, &rc);
    check(st == MGNUM_SINGULAR, "5x5 of rank 4 (row 5 a combination of decimal fractions): singular (rcond %.1e)", rc);
    double zr[4] = {1, 2, 0, 0};
    check(mgnum_inverse(2, zr, out, &rc) == MGNUM_SINGULAR && rc == 0, "a zero row: singular");
    double zero = 0, four = 4, q;
    check(mgnum_inverse(1, &zero, &q, NULL) == MGNUM_SINGULAR && mgnum_inverse(1, &four, &q, NULL) == MGNUM_OK && q == 0.25,
          "1x1: 0 singular, 4 gives 0.25");
    double sw[4] = {0, 1, 1, 0};
    check(mgnum_det(2, sw, &det) == MGNUM_OK && det == -1, "[0, 1; 1, 0]: determinant -1 (the row exchange's sign)");
    double inf[4] = {1, INFINITY, 0, 1};
    check(mgnum_inverse(2, inf, out, NULL) == MGNUM_NOT_FINITE && mgnum_det(2, inf, &det) == MGNUM_NOT_FINITE,
          "an infinite element: MGNUM_NOT_FINITE");
}
/* }==== */

int main(void)
{
    test_chain();
    test_inertia();
    test_nonsymmetric();
    test_inverse();
    printf("%d checks, %d failed\n", n_checks, n_failed);
    return n_failed != 0;
}
