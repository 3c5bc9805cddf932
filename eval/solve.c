/* eval/solve.c - the linear solver of Solve, SolveDt and ODE(eqs, unknowns): the unknowns'
 * names resolved, the equations split into A x = b, solved symbolically (Cramer's rule up to
 * 3 unknowns, else Gaussian elimination); the recursive form of ODE(Kane, ...). */
#include "solve.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dims.h"
#include "ent.h"
#include "lower.h"
#include "symtab.h"
#include "value.h"

int solve_unknown(Eval *ev, Ast *a, Unknown *u)
{
    int marks = 0;
    Ast *n = a;
    if (n->kind == AST_MARK) {
        marks = n->marks;
        n = n->a;
    }
    if (n->kind != AST_NAME || n->suffix) {
        diag_error(a->loc, "Solve expects the names of the unknowns");
        return 0;
    }
    Ent *e = ev_lookup(ev, n->text);
    if (!e) {
        diag_error(n->loc, "'%s' is not declared", n->text);
        return 0;
    }
    if (e->kind == E_FAILED)
        return 0;
    if (e->kind == E_VAR && marks > e->order && marks <= MAX_ORDER) {
        /* a derivative above the declared order (language.md 1.4), reported once (Diagnostics) */
        if (marks > e->failed_order) {
            char q[MAX_ORDER + 1];
            memset(q, '\'', (size_t)marks);
            q[marks] = 0;
            diag_error(a->loc, "'%s%s' is not declared; declare Variable %s%s", e->name, q, e->name, q);
            e->failed_order = marks;
        }
        return 0;
    }
    if ((e->kind != E_VAR && e->kind != E_SPEC) || marks > e->order || marks > MAX_ORDER) {
        diag_error(a->loc, "'%s' cannot be solved for: it is not a variable, a derivative or a specified quantity",
                   ast_source_text(a->loc));
        return 0;
    }
    u->e = e;
    u->k = marks;
    u->sym = ev_deriv_sym(e, marks);
    u->loc = a->loc;
    return 1;
}

typedef struct ZeroSet { Unknown *u; int n; } ZeroSet;

static Ex *zero_unknowns(Sym *s, void *ctx)
{
    ZeroSet *z = ctx;
    for (int i = 0; i < z->n; i++)
        if (z->u[i].sym == s)
            return ex_zero;
    if (s->kind == SYM_NAME && s->def) {
        for (int i = 0; i < z->n; i++)
            if (ex_depends_on(s->def, z->u[i].sym))
                return ex_subst(s->def, zero_unknowns, ctx);
    }
    return NULL;
}

/* num/den, with a monomial denominator divided into each term of a sum:
 * (m*r*w^2 - G*M*m/r^2)/m gives r*w^2 - G*M/r^2 */
static Ex *over(Ex *num, Ex *den)
{
    if (num->kind != EX_ADD || den->kind == EX_ADD)
        return ex_div(num, den);
    int n = num->u.add.n;
    Ex **t = xmalloc((size_t)(n + 1) * sizeof *t);
    for (int i = 0; i < n; i++)
        t[i] = ex_div(ex_mul(ex_num(num->u.add.coefs[i]), num->u.add.terms[i]), den);
    t[n] = ex_div(ex_num(num->u.add.coef), den);
    Ex *r = ex_addv(n + 1, t);
    free(t);
    return r;
}

/* Does e mention one of the unknowns (through assigned names too)?  One pass over the
 * DAG with a visited set, instead of n derivatives per coefficient. */
static int mentions(Ex *e, const ZeroSet *z, IdSet *seen)
{
    if (e->kind == EX_NUM || !idset_add(seen, e->id))
        return 0;
    switch (e->kind) {
    case EX_NUM: return 0;
    case EX_SYM:
        for (int i = 0; i < z->n; i++)
            if (z->u[i].sym == e->u.sym)
                return 1;
        return e->u.sym->kind == SYM_NAME && e->u.sym->def && mentions(e->u.sym->def, z, seen);
    case EX_ADD:
        for (int i = 0; i < e->u.add.n; i++)
            if (mentions(e->u.add.terms[i], z, seen))
                return 1;
        return 0;
    case EX_MUL:
        for (int i = 0; i < e->u.mul.n; i++)
            if (mentions(e->u.mul.bases[i], z, seen))
                return 1;
        return 0;
    case EX_POW: return mentions(e->u.pow.base, z, seen) || mentions(e->u.pow.exp, z, seen);
    case EX_FN:
        for (int i = 0; i < e->u.fn.n; i++)
            if (mentions(e->u.fn.args[i], z, seen))
                return 1;
        return 0;
    }
    return 0;
}

/* eqs = A x - b with A and b free of the unknowns x; 0 (after the error) if not linear */
static int linear_system(Ex **eqs, Loc *locs, int n, Unknown *u, Ex **A, Ex **b)
{
    ZeroSet z = {u, n};
    Sym **xs = xmalloc((size_t)n * sizeof *xs);
    for (int k = 0; k < n; k++)
        xs[k] = u[k].sym;
    LinSplit *ls = ex_linear_split_begin(n, xs);      /* one memo for all the rows */
    for (int i = 0; i < n; i++) {
        /* one pass finds the coefficients of a visibly linear equation */
        if (ex_linear_split_next(ls, eqs[i], A + i * n, &b[i])) {
            b[i] = ex_neg(b[i]);
            continue;
        }
        for (int j = 0; j < n; j++) {
            Ex *a = ex_diff(eqs[i], u[j].sym);
            IdSet seen = {0};
            int dep = mentions(a, &z, &seen);
            idset_free(&seen);
            for (int k = 0; dep && k < n; k++) {
                Ex *dd = ex_diff(a, u[k].sym);
                if (!ex_is_zero(dd) && !expr_is_zero_numeric(dd, 3)) {
                    diag_error(locs[i], "equation %d is not linear in '%s'", i + 1, u[k].sym->name);
                    ex_linear_split_end(ls);
                    free(xs);
                    return 0;
                }
            }
            A[i * n + j] = dep ? ex_subst(a, zero_unknowns, &z) : a;
        }
        b[i] = ex_neg(ex_subst(eqs[i], zero_unknowns, &z));
    }
    ex_linear_split_end(ls);
    free(xs);
    return 1;
}

/* A pivot for the symbolic elimination: not identically zero.  It is evaluated at random
 * values of its symbols (in [0.5, 1.5]); a deep eliminated expression carries a large
 * rounding estimate, so a plain value well away from zero is the test here. */
static double pivot_value(Sym *s, void *ctx)
{
    uint64_t h = (uint64_t)s->id * 0x9e3779b97f4a7c15ull ^ (uint64_t)(intptr_t)ctx * 0xbf58476d1ce4e5b9ull;
    h ^= h >> 31;
    h *= 0x94d049bb133111ebull;
    h ^= h >> 29;
    return 0.5 + (double)(h >> 11) / 9007199254740992.0;
}

static int pivot_nonzero(Ex *e)
{
    for (intptr_t k = 1; k <= 3; k++) {
        double v = ex_eval(e, pivot_value, (void *)k);
        if (isfinite(v) && fabs(v) > 1e-9)
            return 1;
    }
    return !expr_is_zero_numeric(e, 2);
}

/* the determinant of an n x n matrix, n <= 3, by cofactors */
static Ex *det3(Ex **M, int n)
{
    if (n == 1)
        return M[0];
    if (n == 2)
        return ex_sub(ex_mul(M[0], M[3]), ex_mul(M[1], M[2]));
    Ex *t[6] = {
        ex_mul(M[0], ex_sub(ex_mul(M[4], M[8]), ex_mul(M[5], M[7]))),
        ex_neg(ex_mul(M[1], ex_sub(ex_mul(M[3], M[8]), ex_mul(M[5], M[6])))),
        ex_mul(M[2], ex_sub(ex_mul(M[3], M[7]), ex_mul(M[4], M[6]))),
    };
    return ex_addv(3, t);
}

/* eqs: lowered equations (= 0).  Solves symbolically; NULL on error. */
Ex **solve_linear(Eval *ev, Ex **eqs, Loc *eqloc, int n, Unknown *u, Loc where)
{
    (void)ev;
    Ex **A = xmalloc((size_t)(n * n) * sizeof *A);
    Ex **b = xmalloc((size_t)n * sizeof *b);
    if (!linear_system(eqs, eqloc, n, u, A, b)) {
        free(A);
        free(b);
        return NULL;
    }
    if (n <= 3) {
        /* Cramer's rule with expanded determinants: small systems (kinematical equations,
         * planar mechanisms) come out in closed form, with sin^2+cos^2 collapsed */
        Ex *d = ex_expand(det3(A, n));
        if (!ex_is_zero(d) && !expr_is_zero_numeric(d, 2)) {
            Ex **x = arena_alloc((size_t)n * sizeof *x);
            for (int j = 0; j < n; j++) {
                Ex *M[9];
                for (int r = 0; r < n; r++)
                    for (int c = 0; c < n; c++)
                        M[r * n + c] = c == j ? b[r] : A[r * n + c];
                x[j] = over(ex_expand(det3(M, n)), d);
            }
            free(A);
            free(b);
            return x;
        }
    }
    /* Gaussian elimination on structurally non-zero pivots */
    int *perm = xmalloc((size_t)n * sizeof *perm);
    for (int i = 0; i < n; i++)
        perm[i] = i;
    for (int c = 0; c < n; c++) {
        int p = -1;
        for (int r = c; r < n; r++)
            if (!ex_is_zero(A[r * n + c]) && pivot_nonzero(A[r * n + c])) {
                p = r;
                break;
            }
        if (p < 0) {
            char names[512] = "";
            for (int j = 0; j < n; j++) {
                size_t l = strlen(names);
                snprintf(names + l, sizeof names - l, "%s'%s'", j ? ", " : "", u[j].sym->name);
            }
            diag_error(where, "cannot solve for %s: the coefficient matrix is singular", names);
            free(A);
            free(b);
            free(perm);
            return NULL;
        }
        if (p != c) {
            for (int j = 0; j < n; j++) {
                Ex *t = A[c * n + j];
                A[c * n + j] = A[p * n + j];
                A[p * n + j] = t;
            }
            Ex *t = b[c];
            b[c] = b[p];
            b[p] = t;
        }
        for (int r = c + 1; r < n; r++) {
            if (ex_is_zero(A[r * n + c]))
                continue;
            Ex *f = ex_div(A[r * n + c], A[c * n + c]);
            for (int j = c; j < n; j++)
                A[r * n + j] = ex_sub(A[r * n + j], ex_mul(f, A[c * n + j]));
            b[r] = ex_sub(b[r], ex_mul(f, b[c]));
        }
    }
    Ex **x = arena_alloc((size_t)n * sizeof *x);
    for (int i = n - 1; i >= 0; i--) {
        Ex *s = b[i];
        for (int j = i + 1; j < n; j++)
            s = ex_sub(s, ex_mul(A[i * n + j], x[j]));
        x[i] = over(s, A[i * n + i]);
    }
    free(A);
    free(b);
    free(perm);
    return x;
}

/* the equations of Solve's first argument, each meaning "= 0" */
int solve_equations(Eval *ev, Ast *eqa, PtrVec *eqs, PtrVec *locs)
{
    LowerCtx lc = {0};
    Val *l, *r = NULL;
    if (eqa->kind == AST_EQ) {
        l = ev_value(ev, eqa->a, &lc);
        r = ev_value(ev, eqa->b, &lc);
        if (!l || !r)
            return 0;
        if (l->kind == V_SCALAR && r->kind == V_SCALAR)
            dims_eq(eqa->name_loc, l, r);
    } else if (!(l = ev_value(ev, eqa, &lc)))
        return 0;
    int n = l->kind == V_SCALAR ? 1 : l->kind == V_ARRAY ? l->rows : l->kind == V_MATRIX ? l->rows * l->cols : -1;
    if (n < 0) {
        diag_error(eqa->loc, "Solve expects scalar equations, not %s", val_kind_name(l->kind));
        return 0;
    }
    for (int i = 0; i < n; i++) {
        Val *li = l->kind == V_SCALAR ? l : l->el[i];
        Ex *e;
        if (!li || li->kind != V_SCALAR) {
            diag_error(eqa->loc, "Solve expects scalar equations");
            return 0;
        }
        e = li->s;
        if (r) {
            Val *ri = r->kind == V_SCALAR ? r : (r->kind == V_ARRAY || r->kind == V_MATRIX) && i < r->rows * (r->cols ? r->cols : 1) ? r->el[i] : NULL;
            if (!ri || ri->kind != V_SCALAR) {
                diag_error(eqa->loc, "the two sides of the equations do not match");
                return 0;
            }
            e = ex_sub(e, ri->s);
        }
        vec_push(eqs, e);
        Loc *lp = arena_alloc(sizeof *lp);
        *lp = eqa->loc;
        vec_push(locs, lp);
    }
    return 1;
}

int ev_implicit_system(Eval *ev, Stmt *ode, Sym ***xo, Ex ***Ao, Ex ***bo)
{
    PtrVec eqs = {0}, locs = {0};
    if (!solve_equations(ev, ode->args[0], &eqs, &locs))
        return -1;
    int n = ode->nargs - 1;
    if (n < 1) {
        diag_error(ode->kw_loc, "ODE(eqs, ...) needs the unknowns to solve for");
        return -1;
    }
    Unknown *u = arena_alloc((size_t)n * sizeof *u);
    for (int i = 0; i < n; i++) {
        if (!solve_unknown(ev, ode->args[i + 1], &u[i]))
            return -1;
        Ent *e = u[i].e;
        if (e->def[u[i].k]) {
            diag_error(u[i].loc, "'%s' is already defined; ODE(eqs, ...) solves for undefined unknowns", u[i].sym->name);
            return -1;
        }
        if (e->kind == E_VAR && u[i].k != e->order) {
            diag_error(u[i].loc, "'%s' is not the highest derivative of '%s'", u[i].sym->name, e->name);
            return -1;
        }
    }
    if (eqs.n != n) {
        diag_error(ode->kw_loc, "%d equation%s but %d unknown%s", eqs.n, eqs.n == 1 ? "" : "s", n, n == 1 ? "" : "s");
        return -1;
    }
    Ex **A = arena_alloc((size_t)(n * n) * sizeof *A), **b = arena_alloc((size_t)n * sizeof *b);
    Sym **x = arena_alloc((size_t)n * sizeof *x);
    Ex **ev_eqs = arena_alloc((size_t)n * sizeof *ev_eqs);
    Loc *lv = arena_alloc((size_t)n * sizeof *lv);
    for (int i = 0; i < n; i++) {
        ev_eqs[i] = ev_apply_defs(ev, eqs.v[i]);
        lv[i] = *(Loc *)locs.v[i];
    }
    if (!linear_system(ev_eqs, lv, n, u, A, b))
        return -1;
    for (int i = 0; i < n; i++) {
        x[i] = u[i].sym;
        u[i].e->imp_order = u[i].k;
    }
    *xo = x;
    *Ao = A;
    *bo = b;
    return n;
}

/* ODE(Kane, unknowns) in the recursive form that GetDynamicsKane (or GetDynamicsLagrange) made (mech/aba.h),
 * when --eom asks for it or auto chooses it by size, the equations are still those it formed
 * and the unknowns are the rates of its speeds: n, the unknowns and the program; 0 when it
 * does not apply (the dense form is used), -1 on an error (reported) */
int ev_recursive_system(Eval *ev, Stmt *ode, Sym ***xo, MRec **ro)
{
    Ast *a0 = ode->nargs ? ode->args[0] : NULL;
    if (!a0 || a0->kind != AST_NAME || a0->suffix || ev->opt->eom == EOM_DENSE)
        return 0;
    Ent *e = ev_lookup(ev, a0->text);
    if (!e || e->kind != E_ARRAY || !e->rec || !e->val || e->val->kind != V_ARRAY)
        return 0;
    RecProg *rp = e->rec;
    int n = ode->nargs - 1;
    if (!e->rec_lazy) {
        if (ev->opt->eom == EOM_AUTO && rp->nu <= EOM_AUTO_MIN_SPEEDS)
            return 0;
        if (e->val->rows != rp->nu)
            return 0;
        for (int i = 0; i < rp->nu; i++)
            if (!e->val->el[i] || e->val->el[i]->kind != V_SCALAR || e->val->el[i]->s != e->rec_eqs[i])
                return 0;                   /* the script changed an equation */
    }
    if (n != rp->nu)
        return e->rec_lazy ? (diag_error(ode->kw_loc, "%d equation%s but %d unknown%s", rp->nu, rp->nu == 1 ? "" : "s", n,
                                         n == 1 ? "" : "s"), -1) : 0;
    Unknown *u = arena_alloc((size_t)n * sizeof *u);
    int *speed = arena_alloc((size_t)n * sizeof *speed);
    for (int i = 0; i < n; i++) {
        if (!solve_unknown(ev, ode->args[i + 1], &u[i]))
            return -1;
        speed[i] = -1;
        for (int r = 0; r < rp->nu && speed[i] < 0; r++) {
            Ex *d = ex_dt(ex_sym(rp->u[r]));
            if (d->kind == EX_SYM && d->u.sym == u[i].sym)
                speed[i] = r;
        }
        if (speed[i] < 0 || u[i].e->def[u[i].k])
            return e->rec_lazy ? (diag_error(u[i].loc, "'%s' is not the rate of a generalized speed of '%s'",
                                             u[i].sym->name, e->name), -1) : 0;
    }
    MRec *m = arena_alloc(sizeof *m);
    m->n = rp->n;
    m->sym = arena_alloc((size_t)(rp->n + 1) * sizeof *m->sym);
    m->def = arena_alloc((size_t)(rp->n + 1) * sizeof *m->def);
    m->note = arena_alloc((size_t)(rp->n + 1) * sizeof *m->note);
    m->pivot = arena_alloc((size_t)rp->n + 1);
    m->seg = arena_alloc((size_t)(rp->n + 1) * sizeof *m->seg);
    m->segname = arena_alloc((size_t)(rp->n + 1) * sizeof *m->segname);
    for (int k = 0; k < rp->n; k++) {
        m->seg[k] = rp->s[k].seg;
        m->segname[k] = rp->s[k].segname;
        m->sym[k] = rp->s[k].sym;
        m->def[k] = ev_apply_defs(ev, rp->s[k].def);
        m->note[k] = rp->s[k].note;
        m->pivot[k] = (char)rp->s[k].pivot;
    }
    m->x = arena_alloc((size_t)n * sizeof *m->x);
    Sym **x = arena_alloc((size_t)n * sizeof *x);
    for (int i = 0; i < n; i++) {
        x[i] = u[i].sym;
        m->x[i] = ev_apply_defs(ev, rp->acc[speed[i]]);
        u[i].e->imp_order = u[i].k;
    }
    m->nbody = rp->nbody;
    m->njoint = rp->njoint;
    *xo = x;
    *ro = m;
    return n;
}

/* Solve eqs = 0 for the unknowns (ASTs of their names) and define them */
int ev_solve_exprs(Eval *ev, Stmt *s, Ex **eqs, Loc *locs, int n, Ast **unknowns, Loc where)
{
    Unknown *u = arena_alloc((size_t)n * sizeof *u);
    for (int i = 0; i < n; i++)
        if (!solve_unknown(ev, unknowns[i], &u[i]))
            return 0;
    Ex **x = solve_linear(ev, eqs, locs, n, u, where);
    if (!x)
        return 0;
    for (int i = 0; i < n; i++)
        ent_define(ev, u[i].e, u[i].k, x[i], s, '=', u[i].loc);
    return 1;
}
