/* runtime/mgrt_linalg.c - the dense linear solve of ODE(eqs, unknowns):
 * LU decomposition with scaled partial pivoting, at every right-hand-side
 * call.  Rows are scaled by their largest entry, so that equations in very
 * different units (m*r'' next to m*r^2*theta'') pivot and test singularity
 * on equal terms. */
#include <math.h>
#include <string.h>

#include "mgrt.h"

enum { MAX_ROWS = 4096 };

int mgrt_lu_solve(int n, double *A, double *b)
{
    double scale[MAX_ROWS];
    if (n < 1 || n > MAX_ROWS)
        return -1;
    for (int i = 0; i < n; i++) {
        double s = 0;
        for (int j = 0; j < n; j++)
            if (fabs(A[i * n + j]) > s)
                s = fabs(A[i * n + j]);
        if (!(s > 0) || !isfinite(s))
            return -1;                      /* a zero row (or NaN): singular */
        scale[i] = s;
    }
    for (int k = 0; k < n; k++) {
        int p = k;
        for (int i = k + 1; i < n; i++)
            if (fabs(A[i * n + k]) / scale[i] > fabs(A[p * n + k]) / scale[p])
                p = i;
        if (!(fabs(A[p * n + k]) > 1e-13 * scale[p]))
            return -1;
        if (p != k) {
            for (int j = 0; j < n; j++) {
                double t = A[k * n + j];
                A[k * n + j] = A[p * n + j];
                A[p * n + j] = t;
            }
            double t = b[k];
            b[k] = b[p];
            b[p] = t;
            t = scale[k];
            scale[k] = scale[p];
            scale[p] = t;
        }
        for (int i = k + 1; i < n; i++) {
            double f = A[i * n + k] / A[k * n + k];
            if (f == 0)
                continue;
            for (int j = k + 1; j < n; j++)
                A[i * n + j] -= f * A[k * n + j];
            b[i] -= f * b[k];
        }
    }
    for (int i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (int j = i + 1; j < n; j++)
            s -= A[i * n + j] * b[j];
        b[i] = s / A[i * n + i];
    }
    return 0;
}

/* Cholesky A = L L^T in place (lower triangle), then the two triangular solves;
 * -1 if a pivot is not positive (A is not positive definite) */
static int cholesky(int n, double *A, double *b, const double *ref)
{
    for (int j = 0; j < n; j++) {
        double d = A[j * n + j];
        for (int k = 0; k < j; k++)
            d -= A[j * n + k] * A[j * n + k];
        if (!(d > 1e-10 * ref[j]))
            return -1;
        d = sqrt(d);
        A[j * n + j] = d;
        for (int i = j + 1; i < n; i++) {
            double s = A[i * n + j];
            for (int k = 0; k < j; k++)
                s -= A[i * n + k] * A[j * n + k];
            A[i * n + j] = s / d;
        }
    }
    for (int i = 0; i < n; i++) {
        double s = b[i];
        for (int k = 0; k < i; k++)
            s -= A[i * n + k] * b[k];
        b[i] = s / A[i * n + i];
    }
    for (int i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (int k = i + 1; k < n; k++)
            s -= A[k * n + i] * b[k];
        b[i] = s / A[i * n + i];
    }
    return 0;
}

int mgrt_linear_solve(int n, double *A, double *b, double *ref, int symmetric)
{
    if (n < 1 || n > MAX_ROWS)
        return -1;
    double copyA[n <= 64 ? n * n : 1], copyb[n <= 64 ? n : 1];
    int first = 1;
    for (int i = 0; i < n; i++) {
        if (ref[i] > 0)
            first = 0;
    }
    /* the reference scale of each row, from the first call */
    double cur[MAX_ROWS];
    for (int i = 0; i < n; i++) {
        double s = 0;
        for (int j = 0; j < n; j++)
            if (fabs(A[i * n + j]) > s)
                s = fabs(A[i * n + j]);
        cur[i] = s;
        if (first)
            ref[i] = s;
        if (!(s > 1e-10 * ref[i]) || !isfinite(s))
            return -1;                          /* the row has degenerated (or is NaN) */
    }
    if (symmetric && n <= 64) {
        memcpy(copyA, A, (size_t)(n * n) * sizeof *A);
        memcpy(copyb, b, (size_t)n * sizeof *b);
        if (cholesky(n, A, b, cur) == 0)
            return 0;
        memcpy(A, copyA, (size_t)(n * n) * sizeof *A);
        memcpy(b, copyb, (size_t)n * sizeof *b);
    }
    return mgrt_lu_solve(n, A, b);
}
