/* sym/diff.c - D (partial derivative), Dt (total time derivative),
 * substitution, Explicit, Expand, numeric evaluation and the linearity test. */
#include "expr.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- memo of derivatives: (node id, symbol id or 0 for Dt) -> result ---- */

typedef struct Memo { int eid, sid, gen; Ex *r; } Memo;
static Memo *memo;
static size_t memo_cap, memo_n;
static int generation = 1;
static SymDerivFn deriv_hook;

void ex_set_deriv_hook(SymDerivFn f) { deriv_hook = f; }
void ex_defs_changed(void) { generation++; }

static size_t memo_slot(int eid, int sid)
{
    uint64_t h = (uint64_t)eid * 0x9e3779b97f4a7c15ull ^ (uint64_t)sid * 0xc2b2ae3d27d4eb4full;
    return (size_t)(h ^ (h >> 29)) & (memo_cap - 1);
}

static Ex *memo_get(int eid, int sid)
{
    if (!memo_cap)
        return NULL;
    for (size_t j = memo_slot(eid, sid); memo[j].eid; j = (j + 1) & (memo_cap - 1))
        if (memo[j].eid == eid && memo[j].sid == sid)
            return memo[j].gen == generation ? memo[j].r : NULL;
    return NULL;
}

static void memo_put(int eid, int sid, Ex *r)
{
    if (2 * (memo_n + 1) > memo_cap) {
        size_t cap = memo_cap ? 2 * memo_cap : 4096;
        Memo *m = arena_track(xcalloc(cap, sizeof *m));
        Memo *old = memo;
        size_t oldcap = memo_cap;
        memo = m;
        memo_cap = cap;
        memo_n = 0;
        for (size_t i = 0; i < oldcap; i++)
            if (old[i].eid && old[i].gen == generation)
                memo_put(old[i].eid, old[i].sid, old[i].r);
    }
    size_t j = memo_slot(eid, sid);
    while (memo[j].eid && !(memo[j].eid == eid && memo[j].sid == sid))
        j = (j + 1) & (memo_cap - 1);
    if (!memo[j].eid)
        memo_n++;
    memo[j] = (Memo){eid, sid, generation, r};
}

/* ---- differentiation: x == NULL means the total time derivative ---- */

static Ex *deriv(Ex *e, Sym *x);

static Ex *sym_deriv(Sym *s, Sym *x)
{
    if (x) {
        if (s == x)
            return ex_one;
        if (s->kind == SYM_NAME && s->def)
            return deriv(s->def, x);
        return ex_zero;
    }
    switch (s->kind) {
    case SYM_T: return ex_one;
    case SYM_PI: case SYM_CONST: return ex_zero;
    case SYM_VAR: case SYM_SPEC: {
        Sym *d = s->deriv ? s->deriv : deriv_hook ? deriv_hook(s) : NULL;
        return d ? ex_sym(d) : ex_zero;
    }
    case SYM_NAME: return s->def ? deriv(s->def, NULL) : ex_zero;
    }
    unreachable();
}

static Ex *half(void) { return ex_rat(1, 2); }

/* derivative of a function node, given the derivatives of its arguments */
static Ex *fn_deriv(Ex *e, Sym *x)
{
    Ex **a = e->u.fn.args;
    if (e->u.fn.fn == FN_ATAN2) {
        Ex *dy = deriv(a[0], x), *dx = deriv(a[1], x);
        if (ex_is_zero(dy) && ex_is_zero(dx))
            return ex_zero;
        return ex_div(ex_sub(ex_mul(a[1], dy), ex_mul(a[0], dx)),
                      ex_add(ex_powi(a[1], 2), ex_powi(a[0], 2)));
    }
    if (e->u.fn.fn == FN_MIN || e->u.fn.fn == FN_MAX) {
        /* pairwise: d min(p, q) = (dp + dq)/2 - sign(p - q)*(dp - dq)/2 (+ for max) */
        Ex *p = a[0];
        Ex *q = e->u.fn.n == 2 ? a[1] : ex_fn(e->u.fn.fn, e->u.fn.n - 1, a + 1);
        Ex *dp = deriv(p, x), *dq = deriv(q, x);
        if (ex_is_zero(dp) && ex_is_zero(dq))
            return ex_zero;
        Ex *s = ex_mul(ex_fn1(FN_SIGN, ex_sub(p, q)), ex_mul(half(), ex_sub(dp, dq)));
        Ex *m = ex_mul(half(), ex_add(dp, dq));
        return e->u.fn.fn == FN_MIN ? ex_sub(m, s) : ex_add(m, s);
    }
    Ex *u = a[0];
    Ex *du = deriv(u, x);
    if (ex_is_zero(du))
        return ex_zero;
    Ex *f = NULL;
    switch (e->u.fn.fn) {
    case FN_SIN: f = ex_fn1(FN_COS, u); break;
    case FN_COS: f = ex_neg(ex_fn1(FN_SIN, u)); break;
    case FN_TAN: f = ex_powi(ex_fn1(FN_COS, u), -2); break;
    case FN_ASIN: f = ex_pow(ex_sub(ex_one, ex_powi(u, 2)), ex_rat(-1, 2)); break;
    case FN_ACOS: f = ex_neg(ex_pow(ex_sub(ex_one, ex_powi(u, 2)), ex_rat(-1, 2))); break;
    case FN_ATAN: f = ex_powi(ex_add(ex_one, ex_powi(u, 2)), -1); break;
    case FN_SINH: f = ex_fn1(FN_COSH, u); break;
    case FN_COSH: f = ex_fn1(FN_SINH, u); break;
    case FN_TANH: f = ex_powi(ex_fn1(FN_COSH, u), -2); break;
    case FN_EXP: f = e; break;
    case FN_LOG: f = ex_powi(u, -1); break;
    case FN_LOG10: f = ex_powi(ex_mul(u, ex_fn1(FN_LOG, ex_int(10))), -1); break;
    case FN_ABS: f = ex_fn1(FN_SIGN, u); break;
    case FN_SIGN: case FN_FLOOR: case FN_CEIL: case FN_ROUND: case FN_INT:
        return ex_zero;
    case FN_ATAN2: case FN_MIN: case FN_MAX: case FN_COUNT:
        unreachable();
    }
    return ex_mul(f, du);
}

static Ex *deriv(Ex *e, Sym *x)
{
    int sid = x ? x->id : 0;
    Ex *r = memo_get(e->id, sid);
    if (r)
        return r;
    switch (e->kind) {
    case EX_NUM:
        return ex_zero;
    case EX_SYM:
        r = sym_deriv(e->u.sym, x);
        break;
    case EX_ADD: {
        int n = e->u.add.n, k = 0;
        Ex **v = xmalloc((size_t)n * sizeof *v);
        for (int i = 0; i < n; i++) {
            Ex *d = deriv(e->u.add.terms[i], x);
            if (!ex_is_zero(d))
                v[k++] = ex_mul(ex_num(e->u.add.coefs[i]), d);
        }
        r = ex_addv(k, v);
        free(v);
        break;
    }
    case EX_MUL: {
        int n = e->u.mul.n, k = 0;
        Ex **v = xmalloc((size_t)n * sizeof *v);
        for (int i = 0; i < n; i++) {
            Ex *b = e->u.mul.bases[i];
            Ex *d = deriv(b, x);
            if (ex_is_zero(d))
                continue;
            /* e * k_i * d(b_i) / b_i: the exponent of b_i drops by one when they merge */
            v[k++] = ex_mul(ex_mul(e, ex_num(e->u.mul.exps[i])), ex_div(d, b));
        }
        r = ex_addv(k, v);
        free(v);
        break;
    }
    case EX_POW: {
        Ex *b = e->u.pow.base, *y = e->u.pow.exp;
        Ex *db = deriv(b, x), *dy = deriv(y, x);
        r = ex_mul(e, ex_add(ex_mul(dy, ex_fn1(FN_LOG, b)), ex_div(ex_mul(y, db), b)));
        break;
    }
    case EX_FN:
        r = fn_deriv(e, x);
        break;
    }
    memo_put(e->id, sid, r);
    return r;
}

Ex *ex_diff(Ex *e, Sym *x) { return deriv(e, x); }
Ex *ex_dt(Ex *e) { return deriv(e, NULL); }

/* ---- rebuilding a tree with a per-call memo ---- */

typedef struct Map { int *keys; Ex **vals; size_t cap, n; } Map;

static Ex *map_get(Map *m, int key)
{
    if (!m->cap)
        return NULL;
    for (size_t j = ((size_t)key * 2654435761u) & (m->cap - 1); m->keys[j]; j = (j + 1) & (m->cap - 1))
        if (m->keys[j] == key)
            return m->vals[j];
    return NULL;
}

static void map_put(Map *m, int key, Ex *v)
{
    if (2 * (m->n + 1) > m->cap) {
        Map g = {0};
        g.cap = m->cap ? 2 * m->cap : 256;
        g.keys = xcalloc(g.cap, sizeof *g.keys);
        g.vals = xcalloc(g.cap, sizeof *g.vals);
        for (size_t i = 0; i < m->cap; i++)
            if (m->keys[i])
                map_put(&g, m->keys[i], m->vals[i]);
        free(m->keys);
        free(m->vals);
        *m = g;
    }
    size_t j = ((size_t)key * 2654435761u) & (m->cap - 1);
    while (m->keys[j] && m->keys[j] != key)
        j = (j + 1) & (m->cap - 1);
    if (!m->keys[j])
        m->n++;
    m->keys[j] = key;
    m->vals[j] = v;
}

static void map_free(Map *m)
{
    free(m->keys);
    free(m->vals);
}

typedef struct Rewriter {
    Map memo;
    SubstFn map;
    void *ctx;
    int expand;
} Rewriter;

static Ex *expand_mul(Ex *a, Ex *b);

static Ex *rewrite(Rewriter *w, Ex *e)
{
    Ex *r = map_get(&w->memo, e->id);
    if (r)
        return r;
    switch (e->kind) {
    case EX_NUM:
        r = e;
        break;
    case EX_SYM:
        r = w->map ? w->map(e->u.sym, w->ctx) : NULL;
        if (!r)
            r = e;
        break;
    case EX_ADD: {
        int n = e->u.add.n;
        Ex **v = xmalloc((size_t)(n + 1) * sizeof *v);
        for (int i = 0; i < n; i++)
            v[i] = ex_mul(ex_num(e->u.add.coefs[i]), rewrite(w, e->u.add.terms[i]));
        v[n] = ex_num(e->u.add.coef);
        r = ex_addv(n + 1, v);
        free(v);
        break;
    }
    case EX_MUL:
        r = ex_num(e->u.mul.coef);
        for (int i = 0; i < e->u.mul.n; i++) {
            Ex *f = ex_pow(rewrite(w, e->u.mul.bases[i]), ex_num(e->u.mul.exps[i]));
            r = w->expand ? expand_mul(r, f) : ex_mul(r, f);
        }
        break;
    case EX_POW:
        r = ex_pow(rewrite(w, e->u.pow.base), rewrite(w, e->u.pow.exp));
        break;
    case EX_FN: {
        int n = e->u.fn.n;
        Ex **v = xmalloc((size_t)n * sizeof *v);
        for (int i = 0; i < n; i++)
            v[i] = rewrite(w, e->u.fn.args[i]);
        r = ex_fn(e->u.fn.fn, n, v);
        free(v);
        break;
    }
    }
    map_put(&w->memo, e->id, r);
    return r;
}

Ex *ex_subst(Ex *e, SubstFn map, void *ctx)
{
    Rewriter w = {{0}, map, ctx, 0};
    Ex *r = rewrite(&w, e);
    map_free(&w.memo);
    return r;
}

static Ex *explicit_map(Sym *s, void *ctx)
{
    (void)ctx;
    return s->kind == SYM_NAME && s->def ? ex_explicit(s->def) : NULL;
}

Ex *ex_explicit(Ex *e) { return ex_subst(e, explicit_map, NULL); }

/* a*b with sums distributed; integer powers of sums are multiplied out */
static Ex *expand_mul(Ex *a, Ex *b)
{
    if (a->kind == EX_MUL && a->u.mul.n == 1 && a->u.mul.bases[0]->kind == EX_ADD
        && num_is_int(a->u.mul.exps[0]) && a->u.mul.exps[0].p > 1 && a->u.mul.exps[0].p <= 16) {
        Ex *s = a->u.mul.bases[0], *p = ex_num(a->u.mul.coef);
        for (int64_t i = 0; i < a->u.mul.exps[0].p; i++)
            p = expand_mul(p, s);
        a = p;
    }
    if (b->kind == EX_MUL && b->u.mul.n == 1 && b->u.mul.bases[0]->kind == EX_ADD
        && num_is_int(b->u.mul.exps[0]) && b->u.mul.exps[0].p > 1 && b->u.mul.exps[0].p <= 16)
        return expand_mul(b, a);
    if (a->kind == EX_ADD) {
        int n = a->u.add.n;
        Ex **v = xmalloc((size_t)(n + 1) * sizeof *v);
        for (int i = 0; i < n; i++)
            v[i] = expand_mul(ex_mul(ex_num(a->u.add.coefs[i]), a->u.add.terms[i]), b);
        v[n] = expand_mul(ex_num(a->u.add.coef), b);
        Ex *r = ex_addv(n + 1, v);
        free(v);
        return r;
    }
    if (b->kind == EX_ADD)
        return expand_mul(b, a);
    return ex_mul(a, b);
}

Ex *ex_expand(Ex *e)
{
    Rewriter w = {{0}, NULL, NULL, 1};
    Ex *r = rewrite(&w, e);
    map_free(&w.memo);
    return r;
}

int ex_depends_on(Ex *e, Sym *s)
{
    return !ex_is_zero(ex_diff(e, s));
}

/* ---- numeric evaluation ---- */

typedef struct Evaluator { Map memo; double *vals; int nvals, cap; SymValueFn val; void *ctx; } Evaluator;

static double eval_rec(Evaluator *ev, Ex *e)
{
    if (e->kind == EX_NUM)
        return num_val(e->u.num);
    Ex *slot = map_get(&ev->memo, e->id);
    if (slot)
        return ev->vals[(intptr_t)slot - 1];
    double v = 0;
    switch (e->kind) {
    case EX_NUM:
        break;
    case EX_SYM:
        if (e->u.sym->kind == SYM_PI)
            v = 3.14159265358979323846;
        else if (e->u.sym->kind == SYM_NAME && e->u.sym->def)
            v = eval_rec(ev, e->u.sym->def);
        else
            v = ev->val ? ev->val(e->u.sym, ev->ctx) : NAN;
        break;
    case EX_ADD:
        v = num_val(e->u.add.coef);
        for (int i = 0; i < e->u.add.n; i++)
            v += num_val(e->u.add.coefs[i]) * eval_rec(ev, e->u.add.terms[i]);
        break;
    case EX_MUL:
        v = num_val(e->u.mul.coef);
        for (int i = 0; i < e->u.mul.n; i++) {
            double b = eval_rec(ev, e->u.mul.bases[i]);
            Num k = e->u.mul.exps[i];
            if (num_is_int(k) && k.p == 1)
                v *= b;
            else if (num_is_int(k) && k.p == -1)
                v /= b;
            else if (num_is_int(k) && k.p == 2)
                v *= b * b;
            else if (!k.flt && k.p == 1 && k.q == 2)
                v *= sqrt(b);
            else
                v *= pow(b, num_val(k));
        }
        break;
    case EX_POW:
        v = pow(eval_rec(ev, e->u.pow.base), eval_rec(ev, e->u.pow.exp));
        break;
    case EX_FN: {
        double x[64];
        int n = e->u.fn.n < 64 ? e->u.fn.n : 64;
        for (int i = 0; i < n; i++)
            x[i] = eval_rec(ev, e->u.fn.args[i]);
        v = fn_apply(e->u.fn.fn, n, x);
        break;
    }
    }
    if (ev->nvals == ev->cap) {
        ev->cap = ev->cap ? 2 * ev->cap : 256;
        ev->vals = xrealloc(ev->vals, (size_t)ev->cap * sizeof *ev->vals);
    }
    ev->vals[ev->nvals++] = v;
    map_put(&ev->memo, e->id, (Ex *)(intptr_t)ev->nvals);
    return v;
}

double ex_eval(Ex *e, SymValueFn val, void *ctx)
{
    Evaluator ev = {{0}, NULL, 0, 0, val, ctx};
    double v = eval_rec(&ev, e);
    map_free(&ev.memo);
    free(ev.vals);
    return v;
}

/* deterministic pseudo-random value in [0.5, 1.5] for (symbol, trial) */
static double random_value(Sym *s, void *ctx)
{
    uint64_t h = (uint64_t)s->id * 0x9e3779b97f4a7c15ull + (uint64_t)(intptr_t)ctx * 0xbf58476d1ce4e5b9ull;
    h ^= h >> 31;
    h *= 0x94d049bb133111ebull;
    h ^= h >> 29;
    return 0.5 + (double)(h >> 11) / 9007199254740992.0;
}

/* the size of e's terms, for a relative zero test */
static double magnitude(Ex *e, void *ctx)
{
    if (e->kind != EX_ADD)
        return fabs(ex_eval(e, random_value, ctx));
    double m = fabs(num_val(e->u.add.coef));
    for (int i = 0; i < e->u.add.n; i++)
        m += fabs(num_val(e->u.add.coefs[i]) * ex_eval(e->u.add.terms[i], random_value, ctx));
    return m;
}

int expr_is_zero_numeric(Ex *e, int trials)
{
    if (ex_is_zero(e))
        return 1;
    if (e->kind == EX_NUM)
        return 0;
    for (int k = 1; k <= trials; k++) {
        void *ctx = (void *)(intptr_t)k;
        double v = ex_eval(e, random_value, ctx);
        double m = magnitude(e, ctx);
        if (!isfinite(v) || fabs(v) > 1e-9 * (m > 1e-300 ? m : 1))
            return 0;
    }
    return 1;
}

/* ---- linearity ---- */

static Sym *zero_sym;
static Ex *zero_map(Sym *s, void *ctx)
{
    if (s == zero_sym)
        return ex_zero;
    if (s->kind == SYM_NAME && s->def && ex_depends_on(s->def, zero_sym))
        return ex_subst(s->def, zero_map, ctx);     /* look through names that hide x */
    return NULL;
}

int ex_linear(Ex *e, Sym *x, Ex **a, Ex **b)
{
    Ex *d = ex_diff(e, x);
    Ex *dd = ex_diff(d, x);
    if (!ex_is_zero(dd) && !expr_is_zero_numeric(dd, 3))
        return 0;
    zero_sym = x;
    *a = ex_subst(ex_diff(e, x), zero_map, NULL);
    *b = ex_subst(e, zero_map, NULL);
    return 1;
}
