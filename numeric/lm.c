/* numeric/lm.c - the damped least-squares solve of language.md 10.7 (numeric/lm.h).
 * Written as plain loops in a fixed order: runtime/driver.py and driver.m repeat every
 * operation, so that NAME.py and NAME.m compute the same doubles as the C program. */
#include <math.h>
#include <stdlib.h>

#include "lm.h"

/* A x = b for the symmetric positive definite n x n A (row-major, the lower triangle and
 * the diagonal read, overwritten by the Cholesky factor L): b becomes x.  0, or -1 when a
 * pivot is not above 1E-13 times its diagonal element of A or not finite. */
static int cholesky_solve(int n, double *A, double *b)
{
    for (int j = 0; j < n; j++) {
        double ajj = A[j * n + j], d = ajj;
        for (int k = 0; k < j; k++)
            d -= A[j * n + k] * A[j * n + k];
        if (!(d > 1e-13 * ajj) || !isfinite(d))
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

static double sum_squares(int m, const double *f)
{
    double s = 0;
    for (int i = 0; i < m; i++)
        s += f[i] * f[i];
    return s;
}

static int all_finite(int k, const double *v)
{
    for (int i = 0; i < k; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

/* max |f_i|; NaN as soon as one is NaN */
static double largest(int m, const double *f)
{
    double w = 0;
    for (int i = 0; i < m; i++)
        if (!(fabs(f[i]) <= w))
            w = isnan(f[i]) || isnan(w) ? NAN : fabs(f[i]);
    return w;
}

static int converged(int m, const double *f, const double *mag)
{
    for (int i = 0; i < m; i++)
        if (!(fabs(f[i]) <= 1e-12 * (1 + mag[i])))
            return 0;
    return 1;
}

int mgnum_lm_solve(int m, int n, double *x, MgnumLmEval eval, void *ctx, MgnumLmResult *res)
{
    res->iterations = 0;
    res->residual = NAN;
    size_t mn = (size_t)m * (size_t)n;
    double *work = m >= 1 && n >= 1 ? malloc(sizeof(double) * (2 * mn + 4 * (size_t)m + (size_t)n * (size_t)n + 2 * (size_t)n)) : NULL;
    if (work == NULL)
        return res->status = MGNUM_LM_NO_MEMORY;
    double *f = work, *J = f + m, *mag = J + mn;             /* at x */
    double *ft = mag + m, *Jt = ft + m, *magt = Jt + mn;     /* at the trial point xt */
    double *A = magt + m, *b = A + (size_t)n * n, *xt = b + n;
    if (eval(ctx, x, f, J, mag) < 0) {
        res->status = MGNUM_LM_EVAL_FAILED;
        goto out;
    }
    double S = sum_squares(m, f), lambda = 0;
    for (int j = 0; j < n; j++) {
        double d = 0;
        for (int i = 0; i < m; i++)
            d += J[i * n + j] * J[i * n + j];
        if (!(d <= lambda))
            lambda = d;
    }
    lambda *= 1e-3;
    for (;;) {
        res->residual = largest(m, f);
        if (converged(m, f, mag)) {
            res->status = MGNUM_LM_CONVERGED;
            break;
        }
        /* only at the guesses: every point a step was taken to has finite f and J */
        if (!all_finite(m, f) || !all_finite((int)mn, J) || !isfinite(lambda)) {
            res->status = MGNUM_LM_NOT_CONVERGED;
            break;
        }
        if (!(lambda > 0)) {
            res->status = MGNUM_LM_ZERO_JACOBIAN;
            break;
        }
        if (res->iterations == MGNUM_LM_MAX_ITERATIONS) {
            res->status = MGNUM_LM_NOT_CONVERGED;
            break;
        }
        res->iterations++;
        for (int j = 0; j < n; j++) {
            for (int k = 0; k <= j; k++) {
                double s = 0;
                for (int i = 0; i < m; i++)
                    s += J[i * n + j] * J[i * n + k];
                A[j * n + k] = s;
            }
            A[j * n + j] += lambda;
            double g = 0;
            for (int i = 0; i < m; i++)
                g += J[i * n + j] * f[i];
            b[j] = -g;
        }
        if (cholesky_solve(n, A, b) == 0) {
            for (int j = 0; j < n; j++)
                xt[j] = x[j] + b[j];
            if (eval(ctx, xt, ft, Jt, magt) == 0 && all_finite(m, ft) && all_finite((int)mn, Jt)) {
                double St = sum_squares(m, ft);
                if (St < S) {
                    double *t;
                    for (int j = 0; j < n; j++)
                        x[j] = xt[j];
                    t = f, f = ft, ft = t;
                    t = J, J = Jt, Jt = t;
                    t = mag, mag = magt, magt = t;
                    S = St;
                    lambda /= 10;
                    continue;
                }
            }
        }
        lambda *= 10;
    }
out:
    free(work);
    return res->status;
}
