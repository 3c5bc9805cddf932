/* eval/check.c - `mgc --check`: every Solve for second derivatives is compared
 * with the same model's equations by Kane's method (with the forces of the
 * script's potential, -dU/dq, added) and by Lagrange's (every added force a
 * generalized force, plus the script's potential), at random states: the
 * three-method agreement as a command. */
#include "eval_int.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct Pick { int trial; Sym **zero; int nzero; } Pick;

static double pick(Sym *s, void *ctx)
{
    Pick *p = ctx;
    for (int i = 0; i < p->nzero; i++)
        if (p->zero[i] == s)
            return 0;
    if (s->kind == SYM_T)
        return 0.3 + 0.1 * p->trial;
    uint64_t h = (uint64_t)s->id * 0x9e3779b97f4a7c15ull ^ (uint64_t)(p->trial + 1) * 0xbf58476d1ce4e5b9ull;
    h ^= h >> 31;
    h *= 0x94d049bb133111ebull;
    h ^= h >> 29;
    return 0.5 + (double)(h >> 11) / 9007199254740992.0;
}

/* solve the n equations eqs (linear in x) numerically at trial t */
static int numeric_solve(Ex **eqs, Sym **x, int n, int trial, double *out)
{
    double A[64], b[8];
    Pick p = {trial, x, n};
    for (int i = 0; i < n; i++) {
        b[i] = -ex_eval(eqs[i], pick, &p);
        for (int j = 0; j < n; j++)
            A[i * n + j] = ex_eval(ex_diff(eqs[i], x[j]), pick, &p);
    }
    for (int k = 0; k < n; k++) {
        int q = k;
        for (int i = k + 1; i < n; i++)
            if (fabs(A[i * n + k]) > fabs(A[q * n + k]))
                q = i;
        if (A[q * n + k] == 0 || !isfinite(A[q * n + k]))
            return 0;
        for (int j = 0; j < n; j++) {
            double t = A[k * n + j];
            A[k * n + j] = A[q * n + j];
            A[q * n + j] = t;
        }
        double t = b[k];
        b[k] = b[q];
        b[q] = t;
        for (int i = k + 1; i < n; i++) {
            double f = A[i * n + k] / A[k * n + k];
            for (int j = k; j < n; j++)
                A[i * n + j] -= f * A[k * n + j];
            b[i] -= f * b[k];
        }
    }
    for (int i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (int j = i + 1; j < n; j++)
            s -= A[i * n + j] * out[j];
        out[i] = s / A[i * n + i];
    }
    return 1;
}

static double compare(const char *what, Ex **eqs, Sym **qdd, Ex **sol, int n)
{
    double worst = 0;
    for (int t = 0; t < 20; t++) {
        double x[8];
        if (!numeric_solve(eqs, qdd, n, t, x)) {
            printf("check: %s: singular at a random state\n", what);
            return INFINITY;
        }
        Pick p = {t, NULL, 0};
        for (int i = 0; i < n; i++) {
            double v = ex_eval(sol[i], pick, &p);
            double d = fabs(v - x[i]) / fmax(fmax(fabs(v), fabs(x[i])), 1e-300);
            if (!isfinite(d))
                d = INFINITY;
            if (d > worst)
                worst = d;
        }
    }
    printf("check: %s and the script's equations: max relative difference %.3e over 20 random states\n", what, worst);
    return worst;
}

static double overall = -1;

void ev_check_solve(Eval *ev, Sym **qdd, Ex **sol, int n, Loc where)
{
    (void)where;
    if (n > 8 || !mech || !mech->N)
        return;
    Sym *q[8], *qd[8];
    for (int i = 0; i < n; i++) {
        Ent *e = qdd[i]->user;
        if (!e || e->kind != E_VAR || qdd[i]->order != 2 || e->def[1] || e->def[0])
            return;                                 /* only accelerations of free coordinates */
        q[i] = ev_deriv_sym(e, 0);
        qd[i] = ev_deriv_sym(e, 1);
    }
    double worst = overall < 0 ? 0 : overall;
    Ex *U = ev->potential;
    if (U)      /* coordinates that Solve defined (q2 = 3*q1) replaced before differentiating */
        U = ev_apply_defs(ev, ex_explicit(U));
    /* Kane, speeds q', with the forces of the potential added: Kane[r] + dU/dq_r */
    Ex **K;
    if (kane_dynamics(n, qd, &K)) {
        Ex **k2 = arena_alloc((size_t)n * sizeof *k2);
        for (int r = 0; r < n; r++)
            k2[r] = U ? ex_add(K[r], ev_apply_defs(ev, ex_diff(U, q[r]))) : K[r];
        double d = compare("Kane's method", k2, qdd, sol, n);
        if (d > worst)
            worst = d;
    } else
        printf("check: Kane's method does not apply: %s\n", mech->err);
    int constrained = 0;
    for (int i = 0; i < ev->ents.n; i++) {
        Ent *e = ev->ents.v[i];
        if (e->kind == E_VAR && e->order >= 1 && e->def[1] && !e->def[0])
            constrained = 1;
    }
    Ex **L;
    if (constrained)
        printf("check: Lagrange's method does not apply: the model has motion constraints\n");
    else if (lagrange_dynamics_energy(n, q, qd, U, &L)) {
        double d = compare("Lagrange's method", L, qdd, sol, n);
        if (d > worst)
            worst = d;
    } else
        printf("check: Lagrange's method does not apply: %s\n", mech->err);
    overall = worst;
}

void ev_check_finish(Eval *ev)
{
    (void)ev;
    if (overall < 0)
        printf("check: no Solve for accelerations to compare\n");
    else
        printf("max relative difference: %.3e\n", overall);
    overall = -1;
}
