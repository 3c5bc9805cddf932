/* numeric/lm.h - the damped least-squares (Levenberg-Marquardt) solve of language.md 10.7.
 *
 * A leaf module, plain C11 with no library: both mgc (the numeric `Solve( eqs, x = guess, ... )`
 * of 7.4, at compile time) and libmgrt (SolveSetInput at the start of a run) link it, and the
 * drivers of NAME.m and NAME.py (runtime/driver.m, driver.py) repeat it operation for
 * operation, so that the three programs take the same steps and fail with the same message.
 *
 * The iteration, from the guesses x:
 *   - r = f(x), J = df/dx (m equations, n unknowns); S = r[0]^2 + ... + r[m-1]^2 in that order;
 *     lambda = 1E-3 * max_j (J^T J)_jj at the guesses;
 *   - converged when every |r_i| <= 1E-12 * (1 + mag_i), mag_i the largest magnitude among
 *     equation i's terms at x (tested at the guesses and after every step taken);
 *   - an iteration is one damped step tried: A = J^T J + lambda*I, b = -J^T r (sums over i
 *     in increasing order), A dx = b by Cholesky; when the factorization succeeds and f, J are
 *     finite at x + dx with a sum of squares below S, the step is taken and lambda /= 10;
 *     otherwise (no step, a non-finite or failed evaluation, or S not lowered) x stays and
 *     lambda *= 10;
 *   - at most MGNUM_LM_MAX_ITERATIONS iterations.
 * The Cholesky factorization fails when a pivot is not above 1E-13 times its diagonal element
 * of A (or is not finite): the step is then not tried. */
#ifndef MGC_NUMERIC_LM_H
#define MGC_NUMERIC_LM_H

enum { MGNUM_LM_MAX_ITERATIONS = 100 };

enum MgnumLmStatus {
    MGNUM_LM_CONVERGED = 0,
    MGNUM_LM_NOT_CONVERGED,    /* 100 iterations, or f or J not finite at the guesses */
    MGNUM_LM_ZERO_JACOBIAN,    /* J = 0 at the guesses (lambda would be 0): no step can be made */
    MGNUM_LM_EVAL_FAILED,      /* eval returned < 0 at the guesses */
    MGNUM_LM_NO_MEMORY
};

/* Evaluate at x (n unknowns): f[m] the residuals, J[i*n + j] = d f_i / d x_j, mag[m] the largest
 * magnitude among each equation's terms (0 when the caller has no terms: an absolute test).
 * 0, or < 0 when the equations cannot be evaluated there. */
typedef int (*MgnumLmEval)(void *ctx, const double *x, double *f, double *J, double *mag);

typedef struct MgnumLmResult {
    int status;                /* enum MgnumLmStatus, also the return value */
    int iterations;            /* damped steps tried (taken or not) */
    double residual;           /* max_i |f_i| at the returned x (NaN when f is NaN there) */
} MgnumLmResult;

/* Solve f(x) = 0 (m >= 1 equations, n >= 1 unknowns; language.md asks m == n, the caller checks)
 * from the guesses in x.  On return x is the solution, or the last point of which a step was
 * taken (the guesses when none was).  eval's last call may have been at a rejected trial point:
 * a caller whose eval has side effects (values written into a model) sets them from x again.
 * Returns res->status. */
int mgnum_lm_solve(int m, int n, double *x, MgnumLmEval eval, void *ctx, MgnumLmResult *res);

#endif
