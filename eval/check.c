/* eval/check.c - `mgc --check`: every Solve and every ODE(eqs, unknowns) that defines the
 * motion (solves for derivatives of speeds or coordinates, with or without algebraic
 * unknowns such as contact forces) is compared, at random states, with the accelerations
 * of the same model derived again by methods independent of the script's equations:
 * Kane's method (the speeds are the unknowns' bases), Gibbs-Appell's equations (partial
 * accelerations instead of partial velocities) and Lagrange's method in the energy form
 * of language.md 7.3 (when the unknowns are second derivatives of free coordinates).
 * The script's equations taken from GetDynamicsKane are not compared with Kane's method
 * (that would compare mgc with itself). One line per comparison,
 *   check: A and B: max relative difference X over N random states
 * and at the end `max relative difference: X`, or `max relative difference: none (REASON)`
 * when no independent method applied. */
#include "eval_int.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the value of each symbol at a random state (trial); fixed symbols take given values */
typedef struct Pick { int trial; int nfix; Sym **fix; const double *val; } Pick;

static double pick(Sym *s, void *ctx)
{
    Pick *p = ctx;
    for (int i = 0; i < p->nfix; i++)
        if (p->fix[i] == s)
            return p->val[i];
    if (s->kind == SYM_T)
        return 0.3 + 0.1 * p->trial;
    uint64_t h = (uint64_t)s->id * 0x9e3779b97f4a7c15ull ^ (uint64_t)(p->trial + 1) * 0xbf58476d1ce4e5b9ull;
    h ^= h >> 31;
    h *= 0x94d049bb133111ebull;
    h ^= h >> 29;
    return 0.5 + (double)(h >> 11) / 9007199254740992.0;
}

/* A x = b by Gaussian elimination with partial pivoting; A, b are overwritten */
static int gauss(double *A, double *b, int n, double *x)
{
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
            s -= A[i * n + j] * x[j];
        x[i] = s / A[i * n + i];
    }
    return 1;
}

/* the n equations eqs = 0, linear in x, solved at trial t with the symbols fix[] fixed */
static int solve_eqs(Ex **eqs, Sym **x, int n, int trial, int nfix, Sym **fix, const double *fixval, double *out)
{
    double *A = xmalloc((size_t)(n * n + n) * sizeof *A), *b = A + n * n;
    Sym **f = xmalloc((size_t)(nfix + n) * sizeof *f);
    double *fv = xcalloc((size_t)(nfix + n) + 1, sizeof *fv);
    for (int i = 0; i < nfix; i++) {
        f[i] = fix[i];
        fv[i] = fixval[i];
    }
    for (int i = 0; i < n; i++)
        f[nfix + i] = x[i];             /* the unknowns at 0: b = -eqs */
    Pick p = {trial, nfix + n, f, fv};
    for (int i = 0; i < n; i++) {
        b[i] = -ex_eval(eqs[i], pick, &p);
        for (int j = 0; j < n; j++)
            A[i * n + j] = ex_eval(ex_diff(eqs[i], x[j]), pick, &p);
    }
    int ok = gauss(A, b, n, out);
    free(A);
    free(f);
    free(fv);
    return ok;
}

static double overall = -1;             /* the largest difference so far; -1: no comparison */
static int motions;                     /* motion definitions seen */
static const char *reason;              /* why the last one had no comparison */

/* The script's motion: unknowns x (na accelerations first, then the algebraic ones), and
 * either their explicit solutions sol[] or the linear system A x = b. */
typedef struct Motion {
    int n, na;
    Sym **x;
    Ex **sol, **A, **b;
} Motion;

static int trials_for(int n) { return n <= 8 ? 20 : n <= 16 ? 6 : 3; }

/* the script's values of all unknowns at trial t */
static int script_values(Motion *m, int t, double *out)
{
    Pick p = {t, 0, NULL, NULL};
    if (m->sol) {
        for (int i = 0; i < m->n; i++)
            out[i] = ex_eval(m->sol[i], pick, &p);
        return 1;
    }
    int n = m->n;
    double *A = xmalloc((size_t)(n * n + n) * sizeof *A), *b = A + n * n;
    for (int i = 0; i < n; i++) {
        b[i] = ex_eval(m->b[i], pick, &p);
        for (int j = 0; j < n; j++)
            A[i * n + j] = ex_eval(m->A[i * n + j], pick, &p);
    }
    int ok = gauss(A, b, n, out);
    free(A);
    return ok;
}

/* the method's equations eqs (na of them, in the accelerations) against the script's */
static void compare(Motion *m, const char *what, Ex **eqs)
{
    int na = m->na, nalg = m->n - na, nt = trials_for(m->n);
    double *sv = xmalloc((size_t)(m->n + na + 1) * sizeof *sv), *mv = sv + m->n;
    double worst = 0;
    for (int t = 0; t < nt; t++) {
        if (!script_values(m, t, sv)) {
            printf("check: %s: the script's equations are singular at a random state\n", what);
            free(sv);
            return;
        }
        /* the algebraic unknowns (contact forces) at the script's values, if the method's equations have them */
        if (!solve_eqs(eqs, m->x, na, t, nalg, m->x + na, sv + na, mv)) {
            printf("check: %s: singular at a random state\n", what);
            free(sv);
            return;
        }
        double scale = 1e-300;
        for (int i = 0; i < na; i++)
            scale = fmax(scale, fmax(fabs(sv[i]), fabs(mv[i])));
        for (int i = 0; i < na; i++) {
            double d = fabs(sv[i] - mv[i]) / scale;
            if (!isfinite(d))
                d = INFINITY;
            if (d > worst)
                worst = d;
        }
    }
    free(sv);
    printf("check: %s and the script's equations: max relative difference %.3e over %d random states\n", what, worst,
           nt);
    if (worst > overall)
        overall = worst;
}

static void not_applied(const char *what, const char *why)
{
    printf("check: %s does not apply: %s\n", what, why);
    reason = arena_printf("%s: %s", what, why);
}

/* source: 'K' if the script's equations come from GetDynamicsKane, 'L' from GetDynamicsLagrange */
static void check_motion(Eval *ev, Motion *m, int source)
{
    int na = m->na;
    motions++;
    if (!mech || !mech->N) {
        printf("check: no method applies: there is no NewtonianFrame, the script's equations are the only derivation\n");
        reason = "no NewtonianFrame: the script's equations are the only derivation";
        return;
    }
    Sym **u = arena_alloc((size_t)na * sizeof *u);     /* the speeds: the accelerations' bases */
    Sym **q = arena_alloc((size_t)na * sizeof *q);
    int speeds_are_qd = 1;
    const char *lag_bad = NULL;
    for (int i = 0; i < na; i++) {
        Ent *e = m->x[i]->user;
        int k = m->x[i]->order;
        u[i] = ev_deriv_sym(e, k - 1);
        q[i] = ev_deriv_sym(e, 0);
        if (k != 2 || e->def[1] || e->def[0]) {
            speeds_are_qd = 0;
            if (!lag_bad)
                lag_bad = arena_printf("'%s' is not the second derivative of a coordinate whose first derivative is "
                                       "free (7.3)", m->x[i]->name);
        }
    }
    Ex *U = ev->potential;
    if (U)      /* coordinates that Solve defined (q2 = 3*q1) replaced before differentiating */
        U = ev_apply_defs(ev, ex_explicit(U));
    const char *pot_bad = U && !speeds_are_qd ? "the script's potential energy needs the speeds q' (7.3)" : NULL;
    /* Kane's method, with the forces of the potential added: Kane[r] + dU/dq_r */
    Ex **K;
    if (source == 'K')
        not_applied("Kane's method", "the script's equations come from it");
    else if (pot_bad)
        not_applied("Kane's method", pot_bad);
    else if (kane_dynamics(na, u, &K)) {
        for (int r = 0; r < na && U; r++)
            K[r] = ex_add(K[r], ev_apply_defs(ev, ex_diff(U, q[r])));
        compare(m, "Kane's method", K);
    } else
        not_applied("Kane's method", mech->err);
    Ex **G;
    if (pot_bad)
        not_applied("Gibbs-Appell's method", pot_bad);
    else if (appell_dynamics(na, m->x, &G)) {
        for (int r = 0; r < na && U; r++)
            G[r] = ex_add(G[r], ev_apply_defs(ev, ex_diff(U, q[r])));
        compare(m, "Gibbs-Appell's method", G);
    } else
        not_applied("Gibbs-Appell's method", mech->err);
    int constrained = 0;
    for (int i = 0; i < ev->ents.n; i++) {
        Ent *e = ev->ents.v[i];
        if (e->kind == E_VAR && e->order >= 1 && e->def[1] && !e->def[0])
            constrained = 1;
    }
    Ex **L;
    if (lag_bad)
        not_applied("Lagrange's method", lag_bad);
    else if (constrained)
        not_applied("Lagrange's method", "the model has motion constraints (7.3)");
    else if (lagrange_dynamics_energy(na, q, u, U, &L))
        compare(m, source == 'L' ? "Lagrange's method (energy form)" : "Lagrange's method", L);
    else
        not_applied("Lagrange's method", mech->err);
}

/* split the unknowns into accelerations (derivatives of variables) and algebraic ones;
 * 0 if none is an acceleration (a static or kinematic Solve: not the motion) */
static int order_unknowns(Sym **x, int n, int *perm)
{
    int na = 0;
    for (int i = 0; i < n; i++) {
        Ent *e = x[i]->user;
        if (e && e->kind == E_VAR && x[i]->kind == SYM_VAR && x[i]->order >= 1)
            perm[na++] = i;
    }
    int k = na;
    for (int i = 0; i < n; i++) {
        Ent *e = x[i]->user;
        if (!(e && e->kind == E_VAR && x[i]->kind == SYM_VAR && x[i]->order >= 1))
            perm[k++] = i;
    }
    return na;
}

static int source_of(Eval *ev, Ast *eqs)
{
    if (!eqs)
        return 0;
    if (eqs->kind == AST_NAME && !eqs->suffix) {
        Ent *e = ev_lookup(ev, eqs->text);
        return e && e->kind == E_ARRAY ? e->method : 0;
    }
    if (eqs->kind == AST_METHOD && (name_eq(eqs->text, "GetDynamicsKane") || name_eq(eqs->text, "GetKaneDynamics")))
        return 'K';
    if (eqs->kind == AST_METHOD && name_eq(eqs->text, "GetDynamicsLagrange"))
        return 'L';
    return 0;
}

void ev_check_solve(Eval *ev, Ast *eqs, Sym **x, Ex **sol, int n)
{
    int *perm = xmalloc((size_t)n * sizeof *perm);
    int na = order_unknowns(x, n, perm);
    if (na) {
        Motion m = {n, na, arena_alloc((size_t)n * sizeof(Sym *)), arena_alloc((size_t)n * sizeof(Ex *)), NULL, NULL};
        for (int i = 0; i < n; i++) {
            m.x[i] = x[perm[i]];
            m.sol[i] = sol[perm[i]];
        }
        check_motion(ev, &m, source_of(ev, eqs));
    }
    free(perm);
}

void ev_check_system(Eval *ev, Ast *eqs, Sym **x, Ex **A, Ex **b, int n)
{
    int *perm = xmalloc((size_t)n * sizeof *perm);
    int na = order_unknowns(x, n, perm);
    if (na) {
        Motion m = {n, na, arena_alloc((size_t)n * sizeof(Sym *)), NULL, arena_alloc((size_t)(n * n) * sizeof(Ex *)),
                    arena_alloc((size_t)n * sizeof(Ex *))};
        for (int i = 0; i < n; i++) {
            m.x[i] = x[perm[i]];
            m.b[i] = b[perm[i]];
            for (int j = 0; j < n; j++)         /* rows in the equations' order, columns permuted */
                m.A[i * n + j] = A[perm[i] * n + perm[j]];
        }
        check_motion(ev, &m, source_of(ev, eqs));
    }
    free(perm);
}

void ev_check_finish(Eval *ev)
{
    (void)ev;
    if (overall >= 0)
        printf("max relative difference: %.3e\n", overall);
    else
        printf("max relative difference: none (%s)\n",
               !motions ? "no Solve or ODE(eqs, unknowns) defines the motion" : reason ? reason : "no method applies");
    overall = -1;
    motions = 0;
    reason = NULL;
}
