/* runtime/mgrt_linalg.c - the dense linear solve of ODE(eqs, unknowns):
 * LU decomposition with scaled partial pivoting, at every right-hand-side
 * call.  Rows are scaled by their largest entry, so that equations in very
 * different units (m*r'' next to m*r^2*theta'') pivot and test singularity
 * on equal terms. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "mgrt.h"

/* Work arrays of n doubles: on the stack up to STACK_ROWS rows, above that from the heap
 * (any size: the system of ODE(eqs, unknowns) has no limit but memory). */
enum { STACK_ROWS = 256 };
typedef struct Work { double *v, buf[STACK_ROWS]; } Work;

static double *work(Work *w, int n)
{
    w->v = n <= STACK_ROWS ? w->buf : malloc((size_t)n * sizeof *w->v);
    if (w->v == NULL) {
        fprintf(stderr, "mgrt: out of memory\n");
        abort();
    }
    return w->v;
}

static void work_free(Work *w)
{
    if (w->v != w->buf)
        free(w->v);
}

static int lu(int n, double *A, double *b, double *scale);

int mgrt_lu_solve(int n, double *A, double *b)
{
    if (n < 1)
        return -1;
    Work ws;
    int rc = lu(n, A, b, work(&ws, n));
    work_free(&ws);
    return rc;
}

static int lu(int n, double *A, double *b, double *scale)
{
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

/* Cholesky A = L L^T in place: L overwrites the lower triangle and the diagonal, the
 * upper triangle keeps A.  Then the two triangular solves.  -1 (b untouched) if a pivot
 * is not positive against its row's scale: A is not positive definite. */
static int cholesky(int n, double *A, double *b, const double *scale, double *inv)
{
    /* inv[j] = 1 / L_jj: n divisions instead of n^2/2 + 2n */
    for (int j = 0; j < n; j++) {
        double d = A[j * n + j];
        for (int k = 0; k < j; k++)
            d -= A[j * n + k] * A[j * n + k];
        if (!(d > 1e-10 * scale[j]))
            return -1;
        d = sqrt(d);
        A[j * n + j] = d;
        inv[j] = 1 / d;
        for (int i = j + 1; i < n; i++) {
            double s = A[i * n + j];
            for (int k = 0; k < j; k++)
                s -= A[i * n + k] * A[j * n + k];
            A[i * n + j] = s * inv[j];
        }
    }
    for (int i = 0; i < n; i++) {
        double s = b[i];
        for (int k = 0; k < i; k++)
            s -= A[i * n + k] * b[k];
        b[i] = s * inv[i];
    }
    for (int i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (int k = i + 1; k < n; k++)
            s -= A[k * n + i] * b[k];
        b[i] = s * inv[i];
    }
    return 0;
}

static int linear_solve(int n, double *A, double *b, double *ref, int symmetric, double *scale, double *diag);

int mgrt_linear_solve(int n, double *A, double *b, double *ref, int symmetric)
{
    if (n < 1)
        return -1;
    Work ws, wd;
    int rc = linear_solve(n, A, b, ref, symmetric, work(&ws, n), work(&wd, n));
    work_free(&ws);
    work_free(&wd);
    return rc;
}

static int linear_solve(int n, double *A, double *b, double *ref, int symmetric, double *scale, double *diag)
{
    int first = !(ref[0] > 0);
    if (symmetric == 2)
        for (int i = 0; i < n; i++)
            for (int j = 0; j < i; j++)
                A[j * n + i] = A[i * n + j];
    if (symmetric) {
        /* a mass matrix: its diagonal bounds every entry (|a_ij| <= sqrt(a_ii a_jj)), so the
         * diagonal is the scale, and Cholesky goes first */
        int ok = 1;
        for (int i = 0; i < n && ok; i++) {
            diag[i] = scale[i] = A[i * n + i];
            if (first)
                ref[i] = diag[i] > 0 ? diag[i] : 1;
            ok = diag[i] > 1e-10 * ref[i] && isfinite(diag[i]);
        }
        Work wi;
        int rc = ok ? cholesky(n, A, b, scale, work(&wi, n)) : -1;
        if (ok)
            work_free(&wi);
        if (rc == 0)
            return 0;
        if (ok)                         /* not positive definite: the upper triangle holds A */
            for (int i = 0; i < n; i++) {
                A[i * n + i] = diag[i];
                for (int j = 0; j < i; j++)
                    A[i * n + j] = A[j * n + i];
            }
        first = 0;
    }
    /* each row's largest entry; against the first call's, a row that has fallen to
     * 1e-10 of it makes the matrix singular (a mechanism at a dead point) */
    for (int i = 0; i < n; i++) {
        double s = 0;
        for (int j = 0; j < n; j++)
            if (fabs(A[i * n + j]) > s)
                s = fabs(A[i * n + j]);
        if (first)
            ref[i] = s > 0 ? s : 1;
        if (!(s > 1e-10 * ref[i]) || !isfinite(s))
            return -1;
    }
    return mgrt_lu_solve(n, A, b);
}
