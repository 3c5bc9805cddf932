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
 * when no independent method applied.  Every Solve is also compared with its own equations
 * solved numerically at the Input state and at states near it that satisfy SolveSetInput
 * (ev_check_input, below). */
#include "check.h"

#include "lm.h"
#include "lower.h"
#include "solve.h"
#include "symtab.h"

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

/* ---- Lagrange's method for speeds other than q' ----
 * With kinematical equations q' = f(q, u) that are linear in the speeds and map them one
 * to one, u = g(q, q') (solved here symbolically), the kinetic energy and the partial
 * velocities are written in q and q' by substituting g for u after the script's
 * definitions, and Lagrange's energy form gives equations in q, q' and, through q'' =
 * Dt(f), the accelerations u'. They are evaluated at q' = f(q, u). */
typedef struct Speeds { Eval *ev; int n; Sym **u; Ex **g; Ex *(*apply)(Ex *, void *); void *ctx; } Speeds;

static Ex *through_speeds(Ex *e, void *ctx)
{
    Speeds *sp = ctx;
    return ex_subst_n(sp->apply(e, sp->ctx), sp->n, sp->u, sp->g);
}

/* u = g(q, q') from q'_j = f_j(q, u): symbolic Gauss-Jordan, NULL if a pivot vanishes */
static Ex **invert_speeds(int n, Sym **qd, Ex **f, Sym **u)
{
    Ex **W = arena_alloc((size_t)(n * (n + 1)) * sizeof *W);      /* [W | q' - w] */
    for (int i = 0; i < n; i++) {
        Ex **a = arena_alloc((size_t)n * sizeof *a), *b;
        if (!ex_linear_split(ex_explicit(f[i]), n, u, a, &b))
            return NULL;
        for (int j = 0; j < n; j++)
            W[i * (n + 1) + j] = a[j];
        W[i * (n + 1) + n] = ex_sub(ex_sym(qd[i]), b);
    }
    for (int k = 0; k < n; k++) {
        int piv = -1;
        for (int i = k; i < n && piv < 0; i++)
            if (!ex_is_zero(W[i * (n + 1) + k]) && !expr_is_zero_numeric(W[i * (n + 1) + k], 4))
                piv = i;
        if (piv < 0)
            return NULL;
        for (int j = 0; j <= n; j++) {
            Ex *t = W[k * (n + 1) + j];
            W[k * (n + 1) + j] = W[piv * (n + 1) + j];
            W[piv * (n + 1) + j] = t;
        }
        Ex *d = W[k * (n + 1) + k];
        for (int j = 0; j <= n; j++)
            W[k * (n + 1) + j] = ex_div(W[k * (n + 1) + j], d);
        for (int i = 0; i < n; i++) {
            Ex *c = W[i * (n + 1) + k];
            if (i == k || ex_is_zero(c))
                continue;
            for (int j = 0; j <= n; j++)
                W[i * (n + 1) + j] = ex_sub(W[i * (n + 1) + j], ex_mul(c, W[k * (n + 1) + j]));
        }
    }
    Ex **g = arena_alloc((size_t)n * sizeof *g);
    for (int i = 0; i < n; i++)
        g[i] = W[i * (n + 1) + n];
    return g;
}

/* the coordinates whose q' the script defined in terms of the speeds u (one each), or NULL */
static int kinematic_coordinates(Eval *ev, int n, Sym **u, Sym **q, Sym **qd, Ex **f, const char **why)
{
    int k = 0;
    for (int i = 0; i < ev->ents.n; i++) {
        Ent *e = ev->ents.v[i];
        if (e->kind != E_VAR || e->order < 1 || !e->def[1] || e->def[0])
            continue;
        int is_speed = 0;
        for (int j = 0; j < n; j++)
            is_speed |= ev_deriv_sym(e, 0) == u[j];
        if (is_speed)
            continue;
        if (k == n) {
            *why = "the kinematical equations define more first derivatives than there are speeds";
            return 0;
        }
        q[k] = ev_deriv_sym(e, 0);
        qd[k] = ev_deriv_sym(e, 1);
        f[k] = e->def[1];
        k++;
    }
    if (k != n)
        *why = arena_printf("the speeds are not the first derivatives of %d coordinates given by kinematical equations (7.3)", n);
    return k == n;
}

static void lagrange_through_speeds(Eval *ev, Motion *m, Sym **u)
{
    int n = m->na;
    Sym **q = arena_alloc((size_t)n * sizeof *q), **qd = arena_alloc((size_t)n * sizeof *qd);
    Ex **f = arena_alloc((size_t)n * sizeof *f);
    const char *why = NULL;
    if (!kinematic_coordinates(ev, n, u, q, qd, f, &why)) {
        not_applied("Lagrange's method", why);
        return;
    }
    Ex **g = invert_speeds(n, qd, f, u);
    if (!g) {
        not_applied("Lagrange's method", "the kinematical equations are not linear and invertible in the speeds");
        return;
    }
    Speeds sp = {ev, n, u, g, mech->apply, mech->apply_ctx};
    mech->apply = through_speeds;
    mech->apply_ctx = &sp;
    ex_defs_changed();
    Ex **L;
    int ok = lagrange_dynamics_energy(n, q, qd, ev->potential, &L);
    mech->apply = sp.apply;
    mech->apply_ctx = sp.ctx;
    ex_defs_changed();
    if (!ok) {
        not_applied("Lagrange's method", mech->err);
        return;
    }
    /* at each state q' = f(q, u): the equations in q' are written back in u */
    Ex **fu = arena_alloc((size_t)n * sizeof *fu);
    for (int j = 0; j < n; j++)
        fu[j] = ev_apply_defs(ev, ex_sym(qd[j]));
    for (int j = 0; j < n; j++)
        L[j] = ex_subst_n(L[j], n, qd, fu);
    compare(m, "Lagrange's method (through the speeds' kinematical equations)", L);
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
    int all_speeds = 1;         /* every unknown the first derivative of a speed */
    for (int i = 0; i < na; i++)
        all_speeds &= m->x[i]->order == 1;
    if (lag_bad && all_speeds)
        lagrange_through_speeds(ev, m, u);
    else if (lag_bad)
        not_applied("Lagrange's method", lag_bad);
    else if (constrained)
        not_applied("Lagrange's method", "the model has motion constraints (7.3)");
    else if (lagrange_dynamics_energy(na, q, u, U, &L))
        compare(m, source == 'L' ? "Lagrange's method (energy form)" : "Lagrange's method", L);
    else
        not_applied("Lagrange's method", mech->err);
}

/* the equations contain a symbol of a mass or an inertia coefficient: they are dynamic */
static int mentions_inertia(Ex **eqs, int neq)
{
    PtrVec syms = {0};
    for (int i = 0; i < mech->points.n; i++) {
        Point *p = mech->points.v[i];
        if (p->mass)
            vec_push(&syms, p->mass);
    }
    for (int i = 0; i < mech->frames.n; i++) {
        Frame *f = mech->frames.v[i];
        if (f->mass)
            vec_push(&syms, f->mass);
        for (int j = 0; f->inertia && j < f->inertia->n; j++)
            vec_push(&syms, f->inertia->t[j].c);
    }
    for (int i = 0; i < syms.n; i++) {
        Ex *m = syms.v[i];          /* the symbols of each mass and inertia coefficient */
        Ex *pair[2];
        Ex *const *ops;
        int no = m->kind == EX_SYM ? 0 : ex_operands(m, pair, &ops);
        for (int j = -1; j < no; j++) {
            Ex *o = j < 0 ? m : ops[j];
            if (o->kind != EX_SYM)
                continue;
            for (int k = 0; k < neq; k++)
                if (eqs[k] && ex_depends_on(eqs[k], o->u.sym))
                    return 1;
        }
    }
    return 0;
}

/* split the unknowns into accelerations and algebraic ones; 0 if none is an acceleration (a
 * static or kinematic Solve: not the motion). x'' and higher are accelerations; x' is one
 * when x is a generalized speed, or, before any SetGeneralizedSpeed, when the equations
 * contain a mass or an inertia (Solve(Kin, qA', qB') solves kinematical equations) */
static int order_unknowns(Eval *ev, Sym **x, int n, Ex **eqs, int neq, int *perm)
{
    int na = 0, dynamic = -1;
    char *acc = xcalloc((size_t)n + 1, 1);
    for (int i = 0; i < n; i++) {
        Ent *e = x[i]->user;
        if (!(e && e->kind == E_VAR && x[i]->kind == SYM_VAR && x[i]->order >= 1))
            continue;
        if (x[i]->order == 1) {
            Sym *base = ev_deriv_sym(e, 0);
            int speed = 0;
            for (int j = 0; j < ev->speeds.n; j++)
                speed |= ev->speeds.v[j] == base;
            if (ev->speeds_set && !speed)
                continue;
            if (!ev->speeds_set) {
                if (dynamic < 0)
                    dynamic = mentions_inertia(eqs, neq);
                if (!dynamic)
                    continue;
            }
        }
        acc[i] = 1;
        perm[na++] = i;
    }
    int k = na;
    for (int i = 0; i < n; i++)
        if (!acc[i])
            perm[k++] = i;
    free(acc);
    return na;
}

/* without mechanics: the unknowns in their order; 1 if one is a derivative (reported as
 * having no independent method) */
static int plain_motion(Sym **x, int n, int *perm)
{
    int any = 0;
    for (int i = 0; i < n; i++) {
        Ent *e = x[i]->user;
        perm[i] = i;
        any |= e && e->kind == E_VAR && x[i]->kind == SYM_VAR && x[i]->order >= 1;
    }
    return any;
}

static int source_of(Eval *ev, Ast *eqs)
{
    if (!eqs)
        return 0;
    if (eqs->kind == AST_NAME && !eqs->suffix) {
        Ent *e = ev_lookup(ev, eqs->text);
        return e && e->kind == E_ARRAY ? e->method : 0;
    }
    const Cmd *c = eqs->kind == AST_METHOD ? cmd_find(eqs->text, CK_METHOD) : NULL;
    if (c && (c->flags & CMD_EOM_KANE))
        return 'K';
    if (c && (c->flags & CMD_EOM_LAGRANGE))
        return 'L';
    return 0;
}

void ev_check_solve(Eval *ev, Ast *eqs, Ex **eqx, Sym **x, Ex **sol, int n)
{
    int *perm = xmalloc((size_t)n * sizeof *perm);
    int na = mech && mech->N ? order_unknowns(ev, x, n, eqx, n, perm) : 0;
    if (!mech || !mech->N)              /* no mechanics: a derivative among the unknowns is the motion */
        na = plain_motion(x, n, perm);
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
    int na = mech && mech->N ? order_unknowns(ev, x, n, A, n * n, perm) : 0;
    if (!mech || !mech->N)
        na = plain_motion(x, n, perm);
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

/* ---- the recursive form against the dense one ---- */

typedef struct RecVals { const MRec *r; double *v; int *slot; size_t cap; Pick p; } RecVals;

static double rec_pick(Sym *s, void *ctx)
{
    RecVals *rv = ctx;
    size_t j = ((size_t)(unsigned)s->id * 2654435761u) & (rv->cap - 1);
    while (rv->slot[j]) {
        if (rv->r->sym[rv->slot[j] - 1] == s)
            return rv->v[rv->slot[j] - 1];
        j = (j + 1) & (rv->cap - 1);
    }
    return pick(s, &rv->p);
}

void ev_check_recursive(Eval *ev, const MRec *r, Sym **rx, int nr, Sym **x, Ex **A, Ex **b, int n)
{
    (void)ev;
    const char *what = "the recursive form (articulated-body algorithm)";
    size_t cap = 16;
    while (cap < 2 * (size_t)r->n + 2)
        cap *= 2;
    RecVals rv = {r, xmalloc((size_t)(r->n + 1) * sizeof(double)), xcalloc(cap, sizeof(int)), cap, {0, 0, NULL, NULL}};
    for (int k = 0; k < r->n; k++) {
        size_t j = ((size_t)(unsigned)r->sym[k]->id * 2654435761u) & (cap - 1);
        while (rv.slot[j])
            j = (j + 1) & (cap - 1);
        rv.slot[j] = k + 1;
    }
    Motion m = {n, n, x, NULL, A, b};
    double *dv = xmalloc((size_t)(n + nr + 1) * sizeof *dv), *rvx = dv + n;
    int nt = trials_for(n);
    double worst = 0;
    for (int t = 0; t < nt; t++) {
        rv.p.trial = t;
        if (!script_values(&m, t, dv)) {
            printf("check: %s: the script's equations are singular at a random state\n", what);
            goto out;
        }
        for (int k = 0; k < r->n; k++)
            rv.v[k] = ex_eval(r->def[k], rec_pick, &rv);
        double scale = 1e-300;
        for (int i = 0; i < nr; i++) {
            rvx[i] = ex_eval(r->x[i], rec_pick, &rv);
            scale = fmax(scale, fabs(rvx[i]));
        }
        for (int i = 0; i < n; i++)
            scale = fmax(scale, fabs(dv[i]));
        for (int i = 0; i < nr; i++) {
            int j = 0;
            while (j < n && x[j] != rx[i])
                j++;
            double d = j < n ? fabs(rvx[i] - dv[j]) / scale : INFINITY;
            if (!isfinite(d))
                d = INFINITY;
            if (d > worst)
                worst = d;
        }
    }
    printf("check: %s and the dense form of the script's equations: max relative difference %.3e over %d random states\n",
           what, worst, nt);
    if (worst > overall)
        overall = worst;
out:
    free(rv.v);
    free(rv.slot);
    free(dv);
}

/* ---- the Solve statements at the Input state ----
 * Random states do not satisfy a model's configuration constraints (the bicycle's front wheel
 * on the ground), and a solution that divides by a coefficient vanishing on them passes there.
 * So every Solve and SolveDt is also compared at the Input state of each model (after its
 * SolveSetInput, by the damped least squares of 10.7) and at INPUT_NEAR states near it that
 * satisfy the SolveSetInput equations too (each other state moved by up to 5% of 1 + its size,
 * the SolveSetInput unknowns solved again): its solution against the equations solved
 * numerically with partial pivoting. */
enum { INPUT_NEAR = 3 };

typedef struct InVals { int n; Sym **s; double *v; int nx; Sym **x; const double *xv; double t; int missing, depth; } InVals;

static double in_val(Sym *s, void *ctx)
{
    InVals *iv = ctx;
    if (s->kind == SYM_T)
        return iv->t;
    for (int i = 0; i < iv->nx; i++)
        if (iv->x[i] == s)
            return iv->xv[i];
    for (int i = 0; i < iv->n; i++)
        if (iv->s[i] == s) {
            iv->missing |= isnan(iv->v[i]);
            return iv->v[i];
        }
    /* a derivative that a later statement defined (psi' in the rear wheel's SolveDt) */
    Ent *e = s->kind == SYM_VAR || s->kind == SYM_SPEC ? s->user : NULL;
    if (e && s->order <= MAX_ORDER && e->def[s->order] && iv->depth < 50) {
        iv->depth++;
        double v = ex_eval(e->def[s->order], in_val, iv);
        iv->depth--;
        return v;
    }
    iv->missing = 1;
    return NAN;
}

static void in_set(InVals *iv, Sym *s, double v)
{
    for (int i = 0; i < iv->n; i++)
        if (iv->s[i] == s) {
            iv->v[i] = v;
            return;
        }
}

typedef struct InLm { InVals *iv; const MSetInput *si; Ex **J; } InLm;

static int in_lm_eval(void *ctx, const double *x, double *f, double *J, double *mag)
{
    InLm *l = ctx;
    int n = l->si->n;
    for (int j = 0; j < n; j++)
        in_set(l->iv, l->si->x[j], x[j]);
    for (int i = 0; i < n; i++) {
        f[i] = ex_eval(l->si->eqs[i], in_val, l->iv);
        mag[i] = 0;
        for (int j = 0; j < n; j++)
            J[i * n + j] = ex_eval(l->J[i * n + j], in_val, l->iv);
        if (!isfinite(f[i]))
            return -1;
    }
    return 0;
}

static int in_setinput(InVals *iv, const MSetInput *si, Ex **J)
{
    int n = si->n;
    double *x = xmalloc((size_t)n * sizeof *x);
    for (int j = 0; j < n; j++)
        x[j] = in_val(si->x[j], iv);
    InLm l = {iv, si, J};
    MgnumLmResult res = {0};
    int ok = mgnum_lm_solve(n, n, x, in_lm_eval, &l, &res) == MGNUM_LM_CONVERGED;
    for (int j = 0; j < n; j++)
        in_set(iv, si->x[j], x[j]);
    free(x);
    return ok;
}

/* the largest difference of r's solution from the numeric one at iv (*mag: the numeric one's
 * largest magnitude); -1: a value is missing (a specified quantity), -2: the equations are
 * singular there */
static double in_compare(InVals *iv, const SolveRecord *r, double *mag)
{
    int n = r->n;
    double *A = xmalloc((size_t)(n * n + 4 * n) * sizeof *A), *b = A + n * n, *x = b + n, *e = x + n, *s = e + n;
    iv->nx = n;
    iv->x = r->x;
    iv->xv = e;
    for (int j = 0; j < n; j++)
        e[j] = 0;
    for (int i = 0; i < n; i++)
        b[i] = -ex_eval(r->eqs[i], in_val, iv);
    for (int j = 0; j < n; j++) {
        e[j] = 1;
        for (int i = 0; i < n; i++)
            A[i * n + j] = ex_eval(r->eqs[i], in_val, iv) + b[i];
        e[j] = 0;
    }
    iv->nx = 0;
    double worst = 0, scale = 0;
    iv->missing = 0;
    for (int j = 0; j < n; j++)
        s[j] = ex_eval(r->sol[j], in_val, iv);
    int ok = !iv->missing;
    for (int i = 0; i < n * n + n; i++)
        ok &= isfinite(A[i]) != 0;
    if (!ok) {
        free(A);
        return -1;
    }
    if (!gauss(A, b, n, x)) {
        free(A);
        return -2;
    }
    for (int j = 0; j < n; j++)
        scale = fmax(scale, fabs(x[j]));
    for (int j = 0; j < n; j++) {
        double d = fabs(s[j] - x[j]);
        worst = isfinite(d) && d <= worst ? worst : isfinite(d) ? d : INFINITY;
    }
    free(A);
    *mag = scale;
    return worst;
}

void ev_check_input(Eval *ev, const Model *m)
{
    if (!ev->solves.n)
        return;
    InVals iv = {0};
    iv.t = m->tInitial;
    iv.s = xmalloc((size_t)(m->nconst + m->nstate + 1) * sizeof *iv.s);
    iv.v = xmalloc((size_t)(m->nconst + m->nstate + 1) * sizeof *iv.v);
    for (int i = 0; i < m->nconst; i++) {
        iv.s[iv.n] = m->consts[i].sym;
        iv.v[iv.n++] = m->consts[i].has_value ? m->consts[i].value : NAN;
    }
    for (int i = 0; i < m->nstate; i++) {
        iv.s[iv.n] = m->states[i].sym;
        iv.v[iv.n++] = m->states[i].has_value ? m->states[i].value : NAN;
    }
    /* the expression constants, in order (each reads those before it) */
    for (int i = 0; i < m->nconst; i++)
        if (m->consts[i].def)
            iv.v[i] = ex_eval(m->consts[i].def, in_val, &iv);
    const MSetInput *si = m->setinput;
    Ex **J = NULL;
    int consistent = 1;
    if (si) {
        J = xmalloc((size_t)(si->n * si->n) * sizeof *J);
        for (int i = 0; i < si->n; i++)
            for (int j = 0; j < si->n; j++)
                J[i * si->n + j] = ex_diff(si->eqs[i], si->x[j]);
        consistent = in_setinput(&iv, si, J);
    }
    /* the EvaluateToNumber values, after SolveSetInput as in the program */
    for (int i = 0; i < m->nconst; i++)
        if (m->consts[i].init)
            iv.v[i] = ex_eval(m->consts[i].init, in_val, &iv);
    for (int i = 0; i < m->nstate; i++)
        if (m->states[i].init)
            iv.v[m->nconst + i] = ex_eval(m->states[i].init, in_val, &iv);
    double *v0 = xmalloc((size_t)(iv.n + 1) * sizeof *v0);
    memcpy(v0, iv.v, (size_t)iv.n * sizeof *v0);
    double *worst = xcalloc((size_t)ev->solves.n + 1, sizeof *worst);
    int *states = xcalloc((size_t)ev->solves.n + 1, sizeof *states);
    /* the differences relative to the largest value at any of the states: at the Input state
     * alone a steady motion's accelerations are 0 to rounding */
    double *scale = xcalloc((size_t)ev->solves.n + 1, sizeof *scale);
    for (int k = 0; k <= INPUT_NEAR && consistent; k++) {
        if (k) {
            memcpy(iv.v, v0, (size_t)iv.n * sizeof *v0);
            for (int i = 0; i < m->nstate; i++) {
                Sym *s = m->states[i].sym;
                int listed = 0;
                for (int j = 0; si && j < si->n; j++)
                    listed |= si->x[j] == s;
                Pick p = {k, 0, NULL, NULL};
                double *v = &iv.v[m->nconst + i];
                if (!listed && isfinite(*v))
                    *v += 0.1 * (pick(s, &p) - 1) * (1 + fabs(*v));
            }
            if (si && !in_setinput(&iv, si, J))
                continue;
        }
        for (int r = 0; r < ev->solves.n; r++) {
            double mag = 0, d = in_compare(&iv, ev->solves.v[r], &mag);
            if (worst[r] >= 0 && (d < 0 || d > worst[r]))
                worst[r] = d;
            if (d >= 0) {
                states[r]++;
                scale[r] = fmax(scale[r], mag);
            }
        }
    }
    for (int r = 0; r < ev->solves.n; r++) {
        const SolveRecord *sr = ev->solves.v[r];
        if (worst[r] >= 0)
            worst[r] = worst[r] == 0 ? 0 : worst[r] / fmax(scale[r], 1e-300);
        if (!consistent)
            printf("check: %s at the Input state: SolveSetInput did not converge there\n", sr->what);
        else if (worst[r] == -1)
            printf("check: %s at the Input state does not apply: a value is missing there\n", sr->what);
        else if (worst[r] == -2)
            printf("check: %s at the Input state: its equations are singular there\n", sr->what);
        else {
            printf("check: %s and its equations solved numerically: max relative difference %.3e at the Input state"
                   " and %d state%s near it%s\n", sr->what, worst[r], states[r] - 1, states[r] == 2 ? "" : "s",
                   si ? " that satisfy SolveSetInput" : "");
            /* it raises the total where a method applied (else: none, as before) */
            if (overall >= 0 && worst[r] > overall)
                overall = worst[r];
        }
    }
    free(worst);
    free(scale);
    free(states);
    free(v0);
    free(J);
    free(iv.s);
    free(iv.v);
}
