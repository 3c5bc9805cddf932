/* tests/unit/test_lm.c - numeric/lm.c, the damped least-squares solve of language.md 10.7,
 * against closed forms:
 *   - the four-bar of 10.7 (La = 1, Lb = 2, Lc = 2, Ln = 1 m, qA = 30 deg) from the guesses
 *     qB = 30 deg, qC = 35 deg: the open assembly qB = 60 deg + asin(1/4), qC = 60 deg - asin(1/4)
 *     to 1e-12 rad, where plain Newton steps from the same guesses (written here) reach the
 *     crossed one, qB = 240 deg - asin(1/4), qC = 240 deg + asin(1/4) (-134.4775, -105.5225 deg);
 *     the first step, which overshoots, is rejected (the sum of squares rises) and retried;
 *   - the same linkage with a ground link too long to close (Ln = 6 m, the crank fixed at 30 deg:
 *     |La Ax> - Ln Ny>| = 5.57 m > Lb + Lc): not converged after 100 iterations, at the
 *     least-squares point, where the coupler and the rocker lie along the gap:
 *     |loop| = |La Ax> - Ln Ny>| - (Lb + Lc);
 *   - the convergence test of 10.7 (1E-12 (1 + the largest term)) and the 100 iterations;
 *   - a trial point where the equations are not defined (sqrt of a negative number, or an eval
 *     that fails there) is rejected, not an error; at the guesses it is the caller's error;
 *   - a zero Jacobian at the guesses; more equations than unknowns; Broyden's tridiagonal
 *     system of 8 unknowns (f_i = (3 - 2 x_i) x_i - x_{i-1} - 2 x_{i+1} + 1).
 * Prints each failing case and the figures; exits 1 on any failure. */
#include "lm.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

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

static const double deg = 3.14159265358979323846 / 180;

/* the angle a - b wrapped into (-pi, pi] */
static double angle_diff(double a, double b)
{
    double d = fmod(a - b, 2 * 3.14159265358979323846);
    if (d > 3.14159265358979323846)
        d -= 2 * 3.14159265358979323846;
    if (d <= -3.14159265358979323846)
        d += 2 * 3.14159265358979323846;
    return d;
}

/* {==== the four-bar of 10.7 ==== */
typedef struct FourBar {
    double La, Lb, Lc, Ln, qA;
    int evals;
    double S[128];                     /* the sum of squares at each evaluation */
} FourBar;

static double max4(double a, double b, double c, double d)
{
    return fmax(fmax(fabs(a), fabs(b)), fmax(fabs(c), fabs(d)));
}

/* loop> = La Ax> + Lb Bx> - Lc Cx> - Ln Ny>, its Nx> and Ny> measures, in qB and qC */
static int fourbar_eval(void *ctx, const double *x, double *f, double *J, double *mag)
{
    FourBar *p = ctx;
    double qB = x[0], qC = x[1];
    f[0] = p->La * cos(p->qA) + p->Lb * cos(qB) - p->Lc * cos(qC);
    f[1] = p->La * sin(p->qA) + p->Lb * sin(qB) - p->Lc * sin(qC) - p->Ln;
    J[0] = -p->Lb * sin(qB), J[1] = p->Lc * sin(qC);
    J[2] = p->Lb * cos(qB), J[3] = -p->Lc * cos(qC);
    mag[0] = max4(p->La * cos(p->qA), p->Lb * cos(qB), p->Lc * cos(qC), 0);
    mag[1] = max4(p->La * sin(p->qA), p->Lb * sin(qB), p->Lc * sin(qC), p->Ln);
    if (p->evals < 128)
        p->S[p->evals] = f[0] * f[0] + f[1] * f[1];
    p->evals++;
    return 0;
}

/* undamped Newton steps, x -= J^-1 f, until the same test as 10.7's, at most 100 */
static int newton(FourBar *p, double *x)
{
    double f[2], J[4], mag[2];
    for (int it = 0; it < 100; it++) {
        fourbar_eval(p, x, f, J, mag);
        if (fabs(f[0]) <= 1e-12 * (1 + mag[0]) && fabs(f[1]) <= 1e-12 * (1 + mag[1]))
            return it;
        double det = J[0] * J[3] - J[1] * J[2];
        x[0] -= (J[3] * f[0] - J[1] * f[1]) / det;
        x[1] -= (J[0] * f[1] - J[2] * f[0]) / det;
    }
    return -1;
}

static void test_fourbar(void)
{
    FourBar p = {1, 2, 2, 1, 30 * deg, 0, {0}};
    double x[2] = {30 * deg, 35 * deg};
    MgnumLmResult res;
    int st = mgnum_lm_solve(2, 2, x, fourbar_eval, &p, &res);
    double wantB = 60 * deg + asin(0.25), wantC = 60 * deg - asin(0.25);
    double eB = fabs(x[0] - wantB), eC = fabs(x[1] - wantC);
    check(st == MGNUM_LM_CONVERGED && res.status == st, "four-bar of 10.7: converged (status %d)", st);
    check(eB < 1e-12 && eC < 1e-12,
          "four-bar of 10.7: qB = %.10f deg (60 + asin(1/4) = %.10f), qC = %.10f deg (%.10f); errors %.1e, %.1e rad (< 1e-12)",
          x[0] / deg, wantB / deg, x[1] / deg, wantC / deg, eB, eC);
    check(fabs(x[0] / deg - 74.47751) < 5e-6 && fabs(x[1] / deg - 45.52249) < 5e-6,
          "four-bar of 10.7: language.md's qB = 74.47751 deg, qC = 45.52249 deg");
    check(p.evals == res.iterations + 1, "four-bar: one evaluation per iteration, and the guesses' (%d, %d iterations)",
          p.evals, res.iterations);
    check(res.iterations >= 2 && p.S[1] > p.S[0],
          "four-bar: the first (undamped-like) step raises |r|^2 from %.4f to %.4f, so it is rejected", p.S[0], p.S[1]);
    double f[2], J[4], mag[2];
    fourbar_eval(&p, x, f, J, mag);
    check(fabs(f[0]) <= 1e-12 * (1 + mag[0]) && fabs(f[1]) <= 1e-12 * (1 + mag[1]) && res.residual == fmax(fabs(f[0]), fabs(f[1])),
          "four-bar: the loop closes to 10.7's test at the result (|r| = %.1e, %.1e m)", fabs(f[0]), fabs(f[1]));

    /* plain Newton from the same guesses: the crossed assembly */
    double xn[2] = {30 * deg, 35 * deg};
    int itn = newton(&p, xn);
    double cB = 240 * deg - asin(0.25), cC = 240 * deg + asin(0.25);
    check(itn > 0 && fabs(angle_diff(xn[0], cB)) < 1e-12 && fabs(angle_diff(xn[1], cC)) < 1e-12,
          "plain Newton from the same guesses reaches the crossed assembly after %d steps: qB = %.4f deg, qC = %.4f deg "
          "(-134.4775, -105.5225 mod 360)", itn, remainder(xn[0], 2 * 3.14159265358979323846) / deg,
          remainder(xn[1], 2 * 3.14159265358979323846) / deg);

    /* a ground link that cannot be reached: the least-squares point */
    FourBar q = {1, 2, 2, 6, 30 * deg, 0, {0}};
    double y[2] = {30 * deg, 35 * deg};
    st = mgnum_lm_solve(2, 2, y, fourbar_eval, &q, &res);
    fourbar_eval(&q, y, f, J, mag);
    double gap = hypot(cos(30 * deg), sin(30 * deg) - 6) - 4, got = hypot(f[0], f[1]);
    check(st == MGNUM_LM_NOT_CONVERGED && res.iterations == MGNUM_LM_MAX_ITERATIONS,
          "Ln = 6 m: not converged after %d iterations (status %d)", res.iterations, st);
    check(fabs(got - gap) < 1e-9 * gap, "Ln = 6 m: stops at the least-squares point, |loop| = %.12f m (closed form %.12f)", got, gap);
    check(fabs(angle_diff(y[0], y[1] + 3.14159265358979323846)) < 1e-6,
          "Ln = 6 m: coupler and rocker opposite, along the gap (qB - qC - 180 deg = %.2e rad)",
          angle_diff(y[0], y[1] + 3.14159265358979323846));
    check(res.residual == fmax(fabs(f[0]), fabs(f[1])), "Ln = 6 m: the residual is the largest |r_i| there (%.1E)", res.residual);
}
/* }==== */

/* {==== one unknown: sqrt(x) = 0.1 from x = 4; the undamped step lands at x < 0 ==== */
typedef struct Sqrt {
    int fail_below_zero;               /* 1: eval returns -1 there; 0: sqrt gives NaN */
    int bad_trials, evals;
} Sqrt;

static int sqrt_eval(void *ctx, const double *x, double *f, double *J, double *mag)
{
    Sqrt *s = ctx;
    s->evals++;
    if (x[0] < 0)
        s->bad_trials++;
    if (x[0] < 0 && s->fail_below_zero)
        return -1;
    f[0] = sqrt(x[0]) - 0.1;
    J[0] = 0.5 / sqrt(x[0]);
    mag[0] = fmax(fabs(sqrt(x[0])), 0.1);
    return 0;
}

static void test_undefined_trial(void)
{
    for (int mode = 0; mode < 2; mode++) {
        Sqrt s = {mode, 0, 0};
        double x = 4;
        MgnumLmResult res;
        int st = mgnum_lm_solve(1, 1, &x, sqrt_eval, &s, &res);
        check(st == MGNUM_LM_CONVERGED && fabs(x - 0.01) < 1e-14 && s.bad_trials >= 1,
              "sqrt(x) = 0.1 from x = 4 (%s at x < 0): %d trial(s) there rejected, x = %.17g after %d iterations",
              mode ? "eval fails" : "NaN", s.bad_trials, x, res.iterations);
    }
    Sqrt s = {1, 0, 0};
    double x = -1;
    MgnumLmResult res;
    check(mgnum_lm_solve(1, 1, &x, sqrt_eval, &s, &res) == MGNUM_LM_EVAL_FAILED && x == -1 && res.iterations == 0,
          "eval fails at the guesses: MGNUM_LM_EVAL_FAILED, x untouched");
    Sqrt t = {0, 0, 0};
    x = -1;
    check(mgnum_lm_solve(1, 1, &x, sqrt_eval, &t, &res) == MGNUM_LM_NOT_CONVERGED && res.iterations == 0 && isnan(res.residual),
          "NaN at the guesses: not converged after 0 iterations, residual NaN");
}
/* }==== */

/* {==== a zero Jacobian; the test of 10.7 and its iteration count ==== */
static int square_eval(void *ctx, const double *x, double *f, double *J, double *mag)
{
    (void)ctx;
    f[0] = x[0] * x[0] - 1;
    J[0] = 2 * x[0];
    mag[0] = fmax(x[0] * x[0], 1);
    return 0;
}

/* f = x - 1 - 1e-13 * (1 + 1e3): a root the test accepts only within 1e-12 (1 + 1e3) */
static int scaled_eval(void *ctx, const double *x, double *f, double *J, double *mag)
{
    int *calls = ctx;
    ++*calls;
    f[0] = 1e3 * (x[0] - 1);
    J[0] = 1e3;
    mag[0] = fmax(fabs(1e3 * x[0]), 1e3);
    return 0;
}

/* a residual that never gets below the test: 10.7's 100 iterations */
static int offset_eval(void *ctx, const double *x, double *f, double *J, double *mag)
{
    int *calls = ctx;
    ++*calls;
    f[0] = x[0] * x[0] + 1;            /* no real root */
    J[0] = 2 * x[0];
    mag[0] = fmax(x[0] * x[0], 1);
    return 0;
}

static void test_limits(void)
{
    double x = 0;
    MgnumLmResult res;
    mgnum_lm_solve(1, 1, &x, square_eval, NULL, &res);
    check(res.status == MGNUM_LM_ZERO_JACOBIAN && res.iterations == 0 && res.residual == 1,
          "x^2 = 1 from x = 0: the Jacobian is zero at the guesses (status %d, %d iterations)", res.status, res.iterations);
    x = 3;
    mgnum_lm_solve(1, 1, &x, square_eval, NULL, &res);
    check(res.status == MGNUM_LM_CONVERGED && fabs(x - 1) <= 1e-12,
          "x^2 = 1 from x = 3: x = %.17g (%d iterations)", x, res.iterations);
    int calls = 0;
    x = 1 + 1e-12;                     /* f = 1e-9 <= 1e-12 (1 + 1e3): converged already */
    check(mgnum_lm_solve(1, 1, &x, scaled_eval, &calls, &res) == MGNUM_LM_CONVERGED && res.iterations == 0 && calls == 1,
          "the test of 10.7 is relative to 1 + the largest term: |f| = 1e-9 with terms of 1e3 is converged at the guesses");
    calls = 0;
    x = 1 + 2e-12;                     /* f = 2e-9: just above the test */
    mgnum_lm_solve(1, 1, &x, scaled_eval, &calls, &res);
    check(res.iterations == 1 && calls == 2 && res.status == MGNUM_LM_CONVERGED,
          "... and just above it one step is taken (%d iterations)", res.iterations);
    calls = 0;
    x = 0.5;
    int st = mgnum_lm_solve(1, 1, &x, offset_eval, &calls, &res);
    check(st == MGNUM_LM_NOT_CONVERGED && res.iterations == 100 && calls == 101,
          "x^2 + 1 = 0: not converged after %d iterations, %d evaluations (1 + one per iteration)", res.iterations, calls);
    check(fabs(x) < 0.5 && res.residual < 1.25 && res.residual == x * x + 1,
          "x^2 + 1 = 0: every step taken lowered |r| (1.25 at x = 0.5): it stops at x = %.3f, residual %.6f", x, res.residual);
}
/* }==== */

/* {==== more equations than unknowns; Broyden's tridiagonal system ==== */
/* the point (3, 4): its distances from (0, 0), (6, 0) and (0, 8) are 5, 5 and 5 */
static int circles_eval(void *ctx, const double *x, double *f, double *J, double *mag)
{
    (void)ctx;
    static const double cx[3] = {0, 6, 0}, cy[3] = {0, 0, 8};
    for (int i = 0; i < 3; i++) {
        double dx = x[0] - cx[i], dy = x[1] - cy[i];
        f[i] = dx * dx + dy * dy - 25;
        J[2 * i] = 2 * dx, J[2 * i + 1] = 2 * dy;
        mag[i] = fmax(fmax(dx * dx, dy * dy), 25);
    }
    return 0;
}

enum { NB = 8 };
static int broyden_eval(void *ctx, const double *x, double *f, double *J, double *mag)
{
    (void)ctx;
    for (int i = 0; i < NB; i++) {
        double xm = i > 0 ? x[i - 1] : 0, xp = i < NB - 1 ? x[i + 1] : 0;
        f[i] = (3 - 2 * x[i]) * x[i] - xm - 2 * xp + 1;
        mag[i] = fmax(fmax(fabs(3 * x[i]), fabs(2 * x[i] * x[i])), fmax(fmax(fabs(xm), fabs(2 * xp)), 1));
        for (int j = 0; j < NB; j++)
            J[i * NB + j] = j == i ? 3 - 4 * x[i] : j == i - 1 ? -1 : j == i + 1 ? -2 : 0;
    }
    return 0;
}

static void test_systems(void)
{
    double x[NB] = {1, 1};
    MgnumLmResult res;
    int st = mgnum_lm_solve(3, 2, x, circles_eval, NULL, &res);
    check(st == MGNUM_LM_CONVERGED && fabs(x[0] - 3) < 1e-13 && fabs(x[1] - 4) < 1e-13,
          "3 equations, 2 unknowns (three circles through (3, 4)): (%.15g, %.15g) after %d iterations", x[0], x[1], res.iterations);
    for (int i = 0; i < NB; i++)
        x[i] = -1;
    st = mgnum_lm_solve(NB, NB, x, broyden_eval, NULL, &res);
    double f[NB], J[NB * NB], mag[NB], worst = 0;
    broyden_eval(NULL, x, f, J, mag);
    int ok = st == MGNUM_LM_CONVERGED;
    for (int i = 0; i < NB; i++) {
        ok &= fabs(f[i]) <= 1e-12 * (1 + mag[i]);
        worst = fmax(worst, fabs(f[i]));
    }
    check(ok, "Broyden's tridiagonal system, 8 unknowns from -1: converged after %d iterations, largest |f_i| %.1e, x1 = %.12f",
          res.iterations, worst, x[0]);
}
/* }==== */

int main(void)
{
    test_fourbar();
    test_undefined_trial();
    test_limits();
    test_systems();
    printf("%d checks, %d failed\n", n_checks, n_failed);
    return n_failed != 0;
}
