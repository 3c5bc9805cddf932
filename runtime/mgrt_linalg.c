/* runtime/mgrt_linalg.c - the dense linear solve of ODE(eqs, unknowns):
 * LU decomposition with scaled partial pivoting, at every right-hand-side
 * call.  Rows are scaled by their largest entry, so that equations in very
 * different units (m*r'' next to m*r^2*theta'') pivot and test singularity
 * on equal terms. */
#include <math.h>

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
