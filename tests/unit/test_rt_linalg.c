/* tests/unit/test_rt_linalg.c - libmgrt's linear solves (runtime/mgrt_linalg.c) at every size:
 * n = 1, 3, and 300 and 600, above the 256 rows whose work arrays live on the stack (issue 26:
 * no fixed-size arrays; the solve had a limit of 4096 rows, and said "singular" above it).
 * A x = b with a known x: a diagonally dominant matrix for LU, a symmetric positive definite one
 * (a mass matrix) for the Cholesky path; each solution within 1e-9 of x (relative). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "mgrt.h"

static int failures;
#define CHECK(cond, ...)                                                                       \
    do {                                                                                       \
        if (cond) {                                                                            \
            printf("ok   ");                                                                   \
        } else {                                                                               \
            printf("FAIL ");                                                                   \
            failures++;                                                                        \
        }                                                                                      \
        printf(__VA_ARGS__);                                                                   \
        printf("\n");                                                                          \
    } while (0)

/* a reproducible number in [-1, 1] */
static double rnd(unsigned *s)
{
    *s = *s * 1103515245u + 12345u;
    return ((*s >> 8) & 0xFFFF) / 32767.5 - 1.0;
}

/* A (n x n), x, b = A x; spd: A = M M^T / n + I, otherwise M with a dominant diagonal */
static void make(int n, int spd, double *A, double *x, double *b)
{
    unsigned s = 26u + (unsigned)n;
    double *M = malloc((size_t)n * n * sizeof *M);
    for (int i = 0; i < n * n; i++)
        M[i] = rnd(&s);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            if (spd) {
                double v = 0;
                for (int k = 0; k < n; k++)
                    v += M[i * n + k] * M[j * n + k];
                A[i * n + j] = v / n + (i == j);
            } else
                A[i * n + j] = M[i * n + j] + (i == j ? n : 0);
        }
    for (int i = 0; i < n; i++)
        x[i] = rnd(&s) * 10;
    for (int i = 0; i < n; i++) {
        b[i] = 0;
        for (int j = 0; j < n; j++)
            b[i] += A[i * n + j] * x[j];
    }
    free(M);
}

static double rel_error(int n, const double *x, const double *y)
{
    double e = 0, m = 0;
    for (int i = 0; i < n; i++) {
        e = fmax(e, fabs(x[i] - y[i]));
        m = fmax(m, fabs(x[i]));
    }
    return e / m;
}

int main(void)
{
    static const int sizes[] = {1, 3, 300, 600};
    for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        int n = sizes[k];
        double *A = malloc((size_t)n * n * sizeof *A), *x = malloc((size_t)n * sizeof *x),
               *b = malloc((size_t)n * sizeof *b), *ref = calloc((size_t)n, sizeof *ref);
        make(n, 0, A, x, b);
        int rc = mgrt_lu_solve(n, A, b);
        double e = rel_error(n, x, b);
        CHECK(rc == 0 && e < 1e-9, "mgrt_lu_solve, n = %d: status %d, relative error %.2e", n, rc, e);
        make(n, 0, A, x, b);
        rc = mgrt_linear_solve(n, A, b, ref, 0);
        e = rel_error(n, x, b);
        CHECK(rc == 0 && e < 1e-9, "mgrt_linear_solve (LU), n = %d: status %d, relative error %.2e", n, rc, e);
        make(n, 1, A, x, b);
        for (int i = 0; i < n; i++)
            ref[i] = 0;
        rc = mgrt_linear_solve(n, A, b, ref, 1);
        e = rel_error(n, x, b);
        CHECK(rc == 0 && e < 1e-9, "mgrt_linear_solve (Cholesky), n = %d: status %d, relative error %.2e", n, rc, e);
        free(A);
        free(x);
        free(b);
        free(ref);
    }
    /* a singular matrix is still one: a zero row */
    double Z[9] = {1, 2, 3, 0, 0, 0, 4, 5, 6}, zb[3] = {1, 1, 1};
    CHECK(mgrt_lu_solve(3, Z, zb) == -1, "a zero row: -1 (singular)");
    return failures ? 1 : 0;
}
