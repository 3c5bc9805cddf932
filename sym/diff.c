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
        /* entries of an earlier generation are dropped; the table doubles only when the
         * live entries need it */
        size_t live = 0;
        for (size_t i = 0; i < memo_cap; i++)
            live += memo[i].eid && memo[i].gen == generation;
        size_t cap = memo_cap ? memo_cap : 4096;
        while (4 * (live + 1) > cap)
            cap *= 2;
        Memo *m = xcalloc(cap, sizeof *m);
        Memo *old = memo;
        size_t oldcap = memo_cap;
        memo = m;
        memo_cap = cap;
        memo_n = 0;
        for (size_t i = 0; i < oldcap; i++)
            if (old[i].eid && old[i].gen == generation)
                memo_put(old[i].eid, old[i].sid, old[i].r);
        free(old);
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
    case SYM_NAME:
        /* a named intermediate may carry its time derivative as a name of its own (SolveDt's
         * dependent speeds and their rates): Dt of the name is that name */
        if (s->deriv)
            return ex_sym(s->deriv);
        return s->def ? deriv(s->def, NULL) : ex_zero;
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

/* the derivative of e by its rule; every child's derivative is memoised already
 * (see deriv), so the calls to deriv() below return at once */
static Ex *deriv_node(Ex *e, Sym *x)
{
    Ex *r = NULL;
    switch (e->kind) {
    case EX_NUM:
        return ex_zero;
    case EX_SYM:
        r = sym_deriv(e->u.sym, x);
        break;
    case EX_ADD: {
        int n = e->u.add.n, k = 0;
        Ex **v = xmalloc((size_t)n * sizeof *v);
        Num *c = xmalloc((size_t)n * sizeof *c);
        for (int i = 0; i < n; i++) {
            Ex *d = deriv(e->u.add.terms[i], x);
            if (!ex_is_zero(d)) {
                v[k] = d;
                c[k++] = e->u.add.coefs[i];
            }
        }
        r = ex_lincomb(k, v, c);
        free(v);
        free(c);
        break;
    }
    case EX_MUL: {
        /* sum over i of coef*k_i * b_i^(k_i - 1) * d(b_i) * prod_{j != i} b_j^k_j,
         * each term built in one go (no intermediate e*k_i or d/b_i nodes) */
        int n = e->u.mul.n, k = 0;
        Ex **v = xmalloc((size_t)n * sizeof *v);
        Ex **bs = xmalloc((size_t)(n + 1) * sizeof *bs);
        Num *ks = xmalloc((size_t)(n + 1) * sizeof *ks);
        memcpy(bs, e->u.mul.bases, (size_t)n * sizeof *bs);
        memcpy(ks, e->u.mul.exps, (size_t)n * sizeof *ks);
        ks[n] = num_int(1);
        for (int i = 0; i < n; i++) {
            Ex *d = deriv(e->u.mul.bases[i], x);
            if (ex_is_zero(d))
                continue;
            ks[i] = num_add(e->u.mul.exps[i], num_int(-1));
            bs[n] = d;
            v[k++] = ex_monomial(num_mul(e->u.mul.coef, e->u.mul.exps[i]), n + 1, bs, ks);
            ks[i] = e->u.mul.exps[i];
        }
        r = ex_addv(k, v);
        free(v);
        free(bs);
        free(ks);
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
    return r;
}

/* Is the derivative of e at hand without differentiating anything below it?
 * Then *r is it. */
static int ready(Ex *e, Sym *x, Ex **r)
{
    if (e->kind == EX_NUM) {
        *r = ex_zero;
        return 1;
    }
    if (e->kind == EX_SYM && !(e->u.sym->kind == SYM_NAME && e->u.sym->def)) {
        *r = sym_deriv(e->u.sym, x);
        return 1;
    }
    *r = memo_get(e->id, x ? x->id : 0);
    return *r != NULL;
}

static int nkids(Ex *e)
{
    switch (e->kind) {
    case EX_ADD: return e->u.add.n;
    case EX_MUL: return e->u.mul.n;
    case EX_FN: return e->u.fn.n;
    case EX_POW: return 2;
    case EX_SYM: return 1;                          /* an assigned name: its definition */
    case EX_NUM: break;
    }
    return 0;
}

static Ex *kid(Ex *e, int i)
{
    switch (e->kind) {
    case EX_ADD: return e->u.add.terms[i];
    case EX_MUL: return e->u.mul.bases[i];
    case EX_FN: return e->u.fn.args[i];
    case EX_POW: return i ? e->u.pow.exp : e->u.pow.base;
    case EX_SYM: return e->u.sym->def;
    case EX_NUM: break;
    }
    return NULL;
}

/* Memoised differentiation in post-order with an explicit stack, so that the
 * depth of an expression is not limited by the C stack. */
static Ex *deriv(Ex *e, Sym *x)
{
    Ex *r;
    if (ready(e, x, &r))
        return r;
    size_t cap = 64, top = 0;
    Ex **stack = xmalloc(cap * sizeof *stack);
    stack[top++] = e;
    while (top > 0) {
        Ex *t = stack[top - 1];
        if (ready(t, x, &r)) {
            top--;
            continue;
        }
        size_t k = (size_t)nkids(t), before = top;
        if (top + k > cap) {
            cap = 2 * (top + k);
            stack = xrealloc(stack, cap * sizeof *stack);
        }
        for (size_t i = 0; i < k; i++) {
            Ex *c = kid(t, (int)i), *rc;
            if (!ready(c, x, &rc))
                stack[top++] = c;
        }
        if (top > before)
            continue;                               /* the children first */
        r = t->kind == EX_SYM ? deriv(t->u.sym->def, x) : deriv_node(t, x);
        memo_put(t->id, x ? x->id : 0, r);
        top--;
    }
    free(stack);
    return memo_get(e->id, x ? x->id : 0);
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
    Map *shared;                /* ex_subst_defs: the memo kept between calls, else &memo */
    SubstFn map;
    void *ctx;
    int expand;                 /* multiply products of sums out */
    int explicit;               /* replace assigned names by their (rewritten) definitions */
} Rewriter;

static Ex *expand_mul(Ex *a, Ex *b);

static Ex *rewrite(Rewriter *w, Ex *e);

/* e with each operand rewritten */
static Ex *rewrite_op(void *w, Ex *e) { return rewrite(w, e); }

static Ex *rewrite(Rewriter *w, Ex *e)
{
    Map *memo = w->shared ? w->shared : &w->memo;
    Ex *r = map_get(memo, e->id);
    if (r)
        return r;
    switch (e->kind) {
    case EX_NUM:
        r = e;
        break;
    case EX_SYM:
        r = w->map ? w->map(e->u.sym, w->ctx) : NULL;
        if (!r && w->explicit && e->u.sym->kind == SYM_NAME && e->u.sym->def)
            r = rewrite(w, e->u.sym->def);      /* one memo for every name: shared names are done once */
        if (!r)
            r = e;
        break;
    case EX_ADD: {
        int n = e->u.add.n;
        Ex **v = xmalloc((size_t)(n + 1) * sizeof *v);
        Num *c = xmalloc((size_t)(n + 1) * sizeof *c);
        int same = 1;
        for (int i = 0; i < n; i++) {
            v[i] = rewrite(w, e->u.add.terms[i]);
            c[i] = e->u.add.coefs[i];
            same &= v[i] == e->u.add.terms[i];
        }
        v[n] = ex_one;
        c[n] = e->u.add.coef;
        r = same ? e : ex_lincomb(n + 1, v, c);     /* unchanged terms: e itself */
        free(v);
        free(c);
        break;
    }
    case EX_MUL:
        if (w->expand) {
            r = ex_num(e->u.mul.coef);
            for (int i = 0; i < e->u.mul.n; i++)
                r = expand_mul(r, ex_pow(rewrite(w, e->u.mul.bases[i]), ex_num(e->u.mul.exps[i])));
        } else {
            r = ex_map_operands(e, rewrite_op, w);
        }
        break;
    case EX_POW:
    case EX_FN:
        r = ex_map_operands(e, rewrite_op, w);
        break;
    }
    map_put(w->shared ? w->shared : &w->memo, e->id, r);   /* the nested calls may have grown it */
    return r;
}

Ex *ex_subst(Ex *e, SubstFn map, void *ctx)
{
    Rewriter w = {{0}, NULL, map, ctx, 0, 0};
    Ex *r = rewrite(&w, e);
    map_free(&w.memo);
    return r;
}

/* One memo for every call with the same map and context until ex_defs_changed(): applying
 * the definitions again to expressions that already had them applied (the equations of
 * motion are applied when formed, when read by name and when ODE takes them) costs a
 * look-up instead of a walk of the whole expression.  Calls may nest (map may call this). */
static Map defs_memo;
static int defs_gen;
static SubstFn defs_fn;
static void *defs_ctx;

Ex *ex_subst_defs(Ex *e, SubstFn map, void *ctx)
{
    if (defs_gen != generation || defs_fn != map || defs_ctx != ctx) {
        map_free(&defs_memo);
        defs_memo = (Map){0};
        defs_gen = generation;
        defs_fn = map;
        defs_ctx = ctx;
    }
    Rewriter w = {{0}, &defs_memo, map, ctx, 0, 0};
    return rewrite(&w, e);
}

void ex_subst_defs_free(void)
{
    map_free(&defs_memo);
    defs_memo = (Map){0};
    defs_fn = NULL;
    defs_ctx = NULL;
}

typedef struct SubstN { int n; Sym **syms; Ex **vals; } SubstN;

static Ex *subst_n_map(Sym *s, void *ctx)
{
    SubstN *m = ctx;
    for (int i = 0; i < m->n; i++)
        if (m->syms[i] == s)
            return m->vals[i];
    return NULL;
}

Ex *ex_subst_n(Ex *e, int n, Sym **syms, Ex **vals)
{
    SubstN m = {n, syms, vals};
    return ex_subst(e, subst_n_map, &m);
}

Ex *ex_explicit(Ex *e)
{
    Rewriter w = {{0}, NULL, NULL, NULL, 0, 1};
    Ex *r = rewrite(&w, e);
    map_free(&w.memo);
    return r;
}

/* The terms of a product of two sums, like terms gathered as they come: n*m products, but new
 * nodes only for the distinct terms (issue 26: a sum of 4,000 terms times itself made 4,000
 * partial sums of 4,000 terms each before adding them, gigabytes). */
typedef struct Acc { Ex **t; Num *c; int n, cap; int *slot; size_t scap; } Acc;

static size_t acc_hash(const Ex *t, size_t cap) { return ((size_t)t->id * 2654435761u) & (cap - 1); }

static void acc_put(Acc *a, Ex *t, Num c)
{
    if (2 * ((size_t)a->n + 1) > a->scap) {
        size_t cap = a->scap ? 2 * a->scap : 256;
        int *s = xcalloc(cap, sizeof *s);
        for (int i = 0; i < a->n; i++) {
            size_t j = acc_hash(a->t[i], cap);
            while (s[j])
                j = (j + 1) & (cap - 1);
            s[j] = i + 1;
        }
        free(a->slot);
        a->slot = s;
        a->scap = cap;
    }
    size_t j = acc_hash(t, a->scap);
    for (; a->slot[j]; j = (j + 1) & (a->scap - 1))
        if (a->t[a->slot[j] - 1] == t) {
            a->c[a->slot[j] - 1] = num_add(a->c[a->slot[j] - 1], c);
            return;
        }
    if (a->n == a->cap) {
        a->cap = a->cap ? 2 * a->cap : 64;
        a->t = xrealloc(a->t, (size_t)a->cap * sizeof *a->t);
        a->c = xrealloc(a->c, (size_t)a->cap * sizeof *a->c);
    }
    a->t[a->n] = t;
    a->c[a->n] = c;
    a->slot[j] = ++a->n;
}

/* c*p into the accumulator, p split into its number and the rest */
static void acc_term(Acc *a, Ex *p, Num c)
{
    if (p->kind == EX_NUM) {
        acc_put(a, ex_one, num_mul(c, p->u.num));
    } else if (p->kind == EX_ADD) {
        for (int i = 0; i < p->u.add.n; i++)
            acc_put(a, p->u.add.terms[i], num_mul(c, p->u.add.coefs[i]));
        acc_put(a, ex_one, num_mul(c, p->u.add.coef));
    } else if (p->kind == EX_MUL && !num_is_one(p->u.mul.coef)) {
        acc_put(a, ex_monomial(num_int(1), p->u.mul.n, p->u.mul.bases, p->u.mul.exps), num_mul(c, p->u.mul.coef));
    } else {
        acc_put(a, p, c);
    }
}

/* an integer power (2 to 16) of a sum, which expand_mul multiplies out */
static int power_of_sum(const Ex *a)
{
    return a->kind == EX_MUL && a->u.mul.n == 1 && a->u.mul.bases[0]->kind == EX_ADD && num_is_int(a->u.mul.exps[0])
           && a->u.mul.exps[0].p > 1 && a->u.mul.exps[0].p <= 16;
}

/* Sums of monomials in at most PK_SYMS symbols with integer exponents 0 < k < 2^15 (a
 * polynomial, as Expand of a tower of squares makes) are multiplied with each term packed
 * into a 64-bit key, 16 bits per symbol: a product is an addition of keys, and only the
 * distinct products become nodes (issue 26: a polynomial of 8,192 terms squared made 67
 * million products through ex_mul, a minute; packed, 2 s).  The products are formed and
 * gathered in the order of the general loop of expand_sums, so the coefficients (floats
 * too) and the order of the terms are the same. */
enum { PK_SYMS = 4, PK_BITS = 16, PK_EXP_MAX = 1 << 15 };

/* the overflow flag as ex_expand found it: an overflow flagged before is a caller's, who may
 * ignore it, and does not end the expansion */
static int ov_before;

/* before the products of one term of a with the m terms of b (and b's constant): each is
 * charged to the node budget, and a coefficient that overflowed 64 bits, or the budget spent,
 * ends the expansion and fails the statement (`number too large for exact arithmetic`,
 * `expression too large`, eval/value.c): multiplying the rest out would only take time
 * (issue 26: a tower of squares of degree 16,384 took minutes after its first overflow) */
static int expand_stopped(int m)
{
    ex_budget_charge(m + 1);
    return (!ov_before && ex_overflowed()) || ex_budget_spent();
}

static size_t pk_hash(uint64_t k, size_t cap) { return (size_t)((k * 0x9e3779b97f4a7c15ull) >> 20) & (cap - 1); }
typedef struct Pack { Sym *s[PK_SYMS]; int ns; } Pack;

static int pack_factor(Pack *pk, const Ex *b, Num k, uint64_t *key)
{
    if (b->kind != EX_SYM || k.flt || k.q != 1 || k.p <= 0 || k.p >= PK_EXP_MAX)
        return 0;
    int i = 0;
    while (i < pk->ns && pk->s[i] != b->u.sym)
        i++;
    if (i == pk->ns) {
        if (pk->ns == PK_SYMS)
            return 0;
        pk->s[pk->ns++] = b->u.sym;
    }
    uint64_t sh = (uint64_t)i * PK_BITS;
    if ((*key >> sh) & ((1u << PK_BITS) - 1))
        return 0;                   /* the same symbol twice: not a canonical product */
    *key |= (uint64_t)k.p << sh;
    return 1;
}

/* the key of every term of sum a (ex_one, the constant, is key 0) */
static int pack_sum(Pack *pk, const Ex *a, uint64_t *keys)
{
    for (int i = 0; i < a->u.add.n; i++) {
        const Ex *t = a->u.add.terms[i];
        keys[i] = 0;
        if (t->kind == EX_SYM) {
            if (!pack_factor(pk, t, num_int(1), &keys[i]))
                return 0;
        } else if (t->kind == EX_MUL && num_is_one(t->u.mul.coef)) {
            for (int j = 0; j < t->u.mul.n; j++)
                if (!pack_factor(pk, t->u.mul.bases[j], t->u.mul.exps[j], &keys[i]))
                    return 0;
        } else {
            return 0;
        }
    }
    keys[a->u.add.n] = 0;
    return 1;
}

static Ex *expand_packed(const Ex *a, const Ex *b, const uint64_t *ka, const uint64_t *kb)
{
    int n = a->u.add.n, m = b->u.add.n, nt = 0, cap = 64;
    uint64_t *key = xmalloc((size_t)cap * sizeof *key);
    Num *coef = xmalloc((size_t)cap * sizeof *coef);
    int *first = xmalloc((size_t)cap * 2 * sizeof *first);     /* the i, j that formed it first */
    size_t scap = 256;
    int *slot = xcalloc(scap, sizeof *slot);
    for (int i = 0; i <= n && !expand_stopped(m); i++) {
        Num ca = i < n ? a->u.add.coefs[i] : a->u.add.coef;
        if (num_is_zero(ca))
            continue;
        for (int j = 0; j <= m; j++) {
            Num cb = j < m ? b->u.add.coefs[j] : b->u.add.coef;
            if (num_is_zero(cb))
                continue;
            uint64_t k = ka[i] + kb[j];
            Num c = num_mul(ca, cb);
            size_t h = pk_hash(k, scap);
            for (; slot[h]; h = (h + 1) & (scap - 1))
                if (key[slot[h] - 1] == k)
                    break;
            if (slot[h]) {
                coef[slot[h] - 1] = num_add(coef[slot[h] - 1], c);
                continue;
            }
            if (nt == cap) {
                cap *= 2;
                key = xrealloc(key, (size_t)cap * sizeof *key);
                coef = xrealloc(coef, (size_t)cap * sizeof *coef);
                first = xrealloc(first, (size_t)cap * 2 * sizeof *first);
            }
            first[2 * nt] = i;
            first[2 * nt + 1] = j;
            key[nt] = k;
            coef[nt] = k ? c : num_mul(c, num_int(1));
            slot[h] = ++nt;
            if (2 * (size_t)nt > scap) {
                scap *= 2;
                free(slot);
                slot = xcalloc(scap, sizeof *slot);
                for (int t = 0; t < nt; t++) {
                    size_t g = pk_hash(key[t], scap);
                    while (slot[g])
                        g = (g + 1) & (scap - 1);
                    slot[g] = t + 1;
                }
            }
        }
    }
    free(slot);
    /* the products made as the general loop makes them, in its order: the same nodes */
    Ex **t = xmalloc((size_t)(nt + 1) * sizeof *t);
    for (int q = 0; q < nt; q++) {
        int i = first[2 * q], j = first[2 * q + 1];
        t[q] = ex_mul(i < n ? a->u.add.terms[i] : ex_one, j < m ? b->u.add.terms[j] : ex_one);
    }
    Ex *r = ex_lincomb(nt, t, coef);
    free(t);
    free(first);
    free(key);
    free(coef);
    return r;
}

/* a*b for two sums */
static Ex *expand_sums(Ex *a, Ex *b)
{
    Acc acc = {0};
    int n = a->u.add.n, m = b->u.add.n;
    {
        Pack pk = {{0}, 0};
        uint64_t *ka = xmalloc((size_t)(n + 1) * sizeof *ka), *kb = xmalloc((size_t)(m + 1) * sizeof *kb);
        Ex *r = pack_sum(&pk, a, ka) && pack_sum(&pk, b, kb) ? expand_packed(a, b, ka, kb) : NULL;
        free(ka);
        free(kb);
        if (r)
            return r;
    }
    for (int i = 0; i <= n && !expand_stopped(m); i++) {
        Ex *ta = i < n ? a->u.add.terms[i] : ex_one;
        Num ca = i < n ? a->u.add.coefs[i] : a->u.add.coef;
        if (num_is_zero(ca))
            continue;
        for (int j = 0; j <= m; j++) {
            Ex *tb = j < m ? b->u.add.terms[j] : ex_one;
            Num cb = j < m ? b->u.add.coefs[j] : b->u.add.coef;
            if (num_is_zero(cb))
                continue;
            Ex *p = ex_mul(ta, tb);
            if (power_of_sum(p))
                p = expand_mul(p, ex_one);
            acc_term(&acc, p, num_mul(ca, cb));
        }
    }
    Ex *r = ex_lincomb(acc.n, acc.t, acc.c);
    free(acc.t);
    free(acc.c);
    free(acc.slot);
    return r;
}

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
    if (a->kind == EX_ADD && b->kind == EX_ADD)
        return expand_sums(a, b);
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
    Rewriter w = {{0}, NULL, NULL, NULL, 1, 0};
    int was = ov_before;
    ov_before = ex_overflowed();
    Ex *r = rewrite(&w, e);
    ov_before = was;
    map_free(&w.memo);
    return r;
}

/* structural: s occurs in e (through definitions); memoised like derivatives,
 * under the key (node id, -symbol id) */
static int depends(Ex *e, Sym *s)
{
    switch (e->kind) {
    case EX_NUM:
        return 0;
    case EX_SYM:
        if (e->u.sym == s)
            return 1;
        return e->u.sym->kind == SYM_NAME && e->u.sym->def ? depends(e->u.sym->def, s) : 0;
    case EX_ADD: case EX_MUL: case EX_POW: case EX_FN:
        break;
    }
    Ex *m = memo_get(e->id, -s->id);
    if (m)
        return m == ex_one;
    int r = 0;
    switch (e->kind) {
    case EX_ADD:
        for (int i = 0; i < e->u.add.n && !r; i++)
            r = depends(e->u.add.terms[i], s);
        break;
    case EX_MUL:
        for (int i = 0; i < e->u.mul.n && !r; i++)
            r = depends(e->u.mul.bases[i], s);
        break;
    case EX_POW:
        r = depends(e->u.pow.base, s) || depends(e->u.pow.exp, s);
        break;
    case EX_FN:
        for (int i = 0; i < e->u.fn.n && !r; i++)
            r = depends(e->u.fn.args[i], s);
        break;
    case EX_NUM: case EX_SYM:
        break;
    }
    memo_put(e->id, -s->id, r ? ex_one : ex_zero);
    return r;
}

int ex_depends_on(Ex *e, Sym *s) { return depends(e, s); }

size_t ex_dag_size(int n, Ex **roots)
{
    size_t cap = 256, top = 0, count = 0;
    unsigned char *seen = xcalloc((size_t)ex_node_count() + 2, 1);
    Ex **stack = xmalloc(cap * sizeof *stack);
    for (int r = 0; r < n; r++) {
        stack[top++] = roots[r];
        while (top > 0) {
            Ex *e = stack[--top];
            if (seen[e->id])
                continue;
            seen[e->id] = 1;
            count++;
            int k = 0;
            Ex **kids = NULL, *pw[2];
            switch (e->kind) {
            case EX_ADD: k = e->u.add.n; kids = e->u.add.terms; break;
            case EX_MUL: k = e->u.mul.n; kids = e->u.mul.bases; break;
            case EX_FN: k = e->u.fn.n; kids = e->u.fn.args; break;
            case EX_POW: k = 2; pw[0] = e->u.pow.base; pw[1] = e->u.pow.exp; kids = pw; break;
            case EX_NUM: case EX_SYM: break;
            }
            if (top + (size_t)k > cap) {
                cap = 2 * (top + (size_t)k);
                stack = xrealloc(stack, cap * sizeof *stack);
            }
            for (int i = 0; i < k; i++)
                if (!seen[kids[i]->id])
                    stack[top++] = kids[i];
        }
    }
    free(seen);
    free(stack);
    return count;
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
        int n = e->u.fn.n;
        double *x = xmalloc((size_t)n * sizeof *x);
        for (int i = 0; i < n; i++)
            x[i] = eval_rec(ev, e->u.fn.args[i]);
        v = fn_apply(e->u.fn.fn, n, x);
        free(x);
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

/* Evaluation with an error scale: m(e) >= |e| estimates the rounding error of
 * e's value in units of the machine epsilon, propagated through every node
 * (sums add the scales of their terms, products their relative errors,
 * functions scale by their slope).  A value well below its scale is zero. */
typedef struct Scaled { Map memo; double *v, *m; int n, cap; int trial; } Scaled;
enum { SIGNED_TRIALS = 1000 };      /* trial numbers from here give symbols either sign */

static double slope(FnId fn, double a, double f)
{
    switch (fn) {
    case FN_SIN: return cos(a);
    case FN_COS: return sin(a);
    case FN_TAN: return 1 + f * f;
    case FN_ASIN: case FN_ACOS: return 1 / sqrt(fabs(1 - a * a));
    case FN_ATAN: return 1 / (1 + a * a);
    case FN_SINH: return cosh(a);
    case FN_COSH: return sinh(a);
    case FN_TANH: return 1 - f * f;
    case FN_EXP: return f;
    case FN_LOG: return 1 / a;
    case FN_LOG10: return 1 / (a * 2.302585092994046);
    case FN_ABS: return 1;
    case FN_SIGN: case FN_FLOOR: case FN_CEIL: case FN_ROUND: case FN_INT:
    case FN_ATAN2: case FN_MIN: case FN_MAX: case FN_COUNT:
        break;
    }
    return 0;
}

static double scaled_rec(Scaled *sc, Ex *e, double *mag)
{
    if (e->kind == EX_NUM) {
        double v = num_val(e->u.num);
        *mag = fabs(v);
        return v;
    }
    Ex *slot = map_get(&sc->memo, e->id);
    if (slot) {
        int i = (int)(intptr_t)slot - 1;
        *mag = sc->m[i];
        return sc->v[i];
    }
    double v = 0, m = 0, mi;
    switch (e->kind) {
    case EX_NUM:
        break;
    case EX_SYM:
        if (e->u.sym->kind == SYM_PI)
            v = 3.14159265358979323846;
        else if (e->u.sym->kind == SYM_NAME && e->u.sym->def)
            v = scaled_rec(sc, e->u.sym->def, &m);
        else {
            v = random_value(e->u.sym, (void *)(intptr_t)sc->trial);
            /* signed trials: each symbol negative or positive (its value's last bit) */
            if (sc->trial >= SIGNED_TRIALS && ((uint64_t)(v * 9007199254740992.0) & 1))
                v = -v;
        }
        if (m < fabs(v))
            m = fabs(v);
        break;
    case EX_ADD:
        v = num_val(e->u.add.coef);
        m = fabs(v);
        for (int i = 0; i < e->u.add.n; i++) {
            double c = num_val(e->u.add.coefs[i]);
            v += c * scaled_rec(sc, e->u.add.terms[i], &mi);
            m += fabs(c) * mi;
        }
        break;
    case EX_MUL: {
        double rel = 1, big = fabs(num_val(e->u.mul.coef));
        v = num_val(e->u.mul.coef);
        for (int i = 0; i < e->u.mul.n; i++) {
            double b = scaled_rec(sc, e->u.mul.bases[i], &mi), k = num_val(e->u.mul.exps[i]);
            v *= pow(b, k);
            if (k > 0)
                big *= pow(mi, k);              /* the scale of b is at least |b| */
            else {
                big *= pow(fabs(b), k);
                rel += -k * (b != 0 ? mi / fabs(b) : INFINITY);
            }
            rel += fabs(k);
        }
        m = big * rel;
        break;
    }
    case EX_POW: {
        double mb, my;
        double b = scaled_rec(sc, e->u.pow.base, &mb), y = scaled_rec(sc, e->u.pow.exp, &my);
        v = pow(b, y);
        m = fabs(v) * (1 + fabs(y) * (b != 0 ? mb / fabs(b) : INFINITY) + fabs(log(fabs(b))) * my);
        break;
    }
    case EX_FN: {
        int n = e->u.fn.n;
        double *x = xmalloc((size_t)n * 2 * sizeof *x), *xm = x + n;
        for (int i = 0; i < n; i++)
            x[i] = scaled_rec(sc, e->u.fn.args[i], &xm[i]);
        v = fn_apply(e->u.fn.fn, n, x);
        m = fabs(v);
        if (e->u.fn.fn == FN_ATAN2) {
            double r2 = x[0] * x[0] + x[1] * x[1];
            m += (fabs(x[1]) * xm[0] + fabs(x[0]) * xm[1]) / r2;
        } else if (e->u.fn.fn == FN_MIN || e->u.fn.fn == FN_MAX) {
            for (int i = 0; i < n; i++)
                m = fmax(m, xm[i]);
        } else if (n == 1) {
            m += fabs(slope(e->u.fn.fn, x[0], v)) * xm[0];
        }
        free(x);
        break;
    }
    }
    if (!(m >= fabs(v)))
        m = isnan(m) ? INFINITY : fabs(v);
    if (sc->n == sc->cap) {
        sc->cap = sc->cap ? 2 * sc->cap : 256;
        sc->v = xrealloc(sc->v, (size_t)sc->cap * sizeof *sc->v);
        sc->m = xrealloc(sc->m, (size_t)sc->cap * sizeof *sc->m);
    }
    sc->v[sc->n] = v;
    sc->m[sc->n] = m;
    sc->n++;
    map_put(&sc->memo, e->id, (Ex *)(intptr_t)sc->n);
    *mag = m;
    return v;
}

static int zero_at_points(Ex *e, int first, int trials)
{
    if (ex_is_zero(e))
        return 1;
    if (e->kind == EX_NUM)
        return 0;
    int zero = 1;
    for (int k = first; k < first + trials && zero; k++) {
        Scaled sc = {{0}, NULL, NULL, 0, 0, k};
        double m, v = scaled_rec(&sc, e, &m);
        zero = isfinite(v) && fabs(v) <= 1e-9 * m;
        map_free(&sc.memo);
        free(sc.v);
        free(sc.m);
    }
    return zero;
}

int expr_is_zero_numeric(Ex *e, int trials) { return zero_at_points(e, 1, trials); }

int expr_is_zero_numeric_signed(Ex *e, int trials)
{
    return zero_at_points(e, 1, trials) && zero_at_points(e, SIGNED_TRIALS, trials);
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
    if (depends(d, x)) {
        Ex *dd = ex_diff(d, x);
        if (!ex_is_zero(dd) && !expr_is_zero_numeric(dd, 3))
            return 0;
    }
    zero_sym = x;
    Ex *ra = ex_subst(d, zero_map, NULL), *rb = ex_subst(e, zero_map, NULL);
    /* sign(x)*x and floor(x) have vanishing second derivatives but are not linear */
    Ex *rest = ex_sub(e, ex_add(ex_mul(ra, ex_sym(x)), rb));
    if (!ex_is_zero(rest) && !expr_is_zero_numeric(rest, 3))
        return 0;
    *a = ra;
    *b = rb;
    return 1;
}

/* ---- linear coefficients in one pass ---- */

typedef struct LinRes { int ok, dep; Ex **a; Ex *b; } LinRes;

typedef struct LinCtx {
    int n;
    Sym **x;
    int *ids;               /* memo: node id -> its result, grown at load 1/2 */
    LinRes **res;
    size_t cap, used;
} LinCtx;

static LinRes *lin_split(LinCtx *c, Ex *e);

static LinRes *lin_slot(LinCtx *c, int id, int *fresh)
{
    if (2 * (c->used + 1) > c->cap) {
        LinCtx g = *c;
        g.cap = c->cap ? 2 * c->cap : 1024;
        g.used = 0;
        g.ids = xcalloc(g.cap, sizeof *g.ids);
        g.res = xcalloc(g.cap, sizeof *g.res);
        for (size_t i = 0; i < c->cap; i++)
            if (c->ids[i]) {
                size_t j = ((size_t)c->ids[i] * 2654435761u) & (g.cap - 1);
                while (g.ids[j])
                    j = (j + 1) & (g.cap - 1);
                g.ids[j] = c->ids[i];
                g.res[j] = c->res[i];
                g.used++;
            }
        free(c->ids);
        free(c->res);
        *c = g;
    }
    size_t j = ((size_t)id * 2654435761u) & (c->cap - 1);
    while (c->ids[j] && c->ids[j] != id)
        j = (j + 1) & (c->cap - 1);
    *fresh = !c->ids[j];
    if (*fresh) {
        c->ids[j] = id;
        c->res[j] = arena_alloc(sizeof(LinRes));
        c->used++;
    }
    return c->res[j];
}


static LinRes *lin_split(LinCtx *c, Ex *e)
{
    int fresh;
    LinRes *r = lin_slot(c, e->id, &fresh);
    if (!fresh)
        return r;
    r->ok = 1;
    r->dep = 0;
    r->a = NULL;
    r->b = e;
    switch (e->kind) {
    case EX_NUM:
        return r;
    case EX_SYM:
        for (int k = 0; k < c->n; k++)
            if (c->x[k] == e->u.sym) {
                r->dep = 1;
                r->a = arena_alloc((size_t)c->n * sizeof *r->a);
                r->a[k] = ex_one;
                r->b = ex_zero;
                return r;
            }
        if (e->u.sym->kind == SYM_NAME && e->u.sym->def) {
            LinRes *d = lin_split(c, e->u.sym->def);
            if (!d->ok || d->dep) {
                *r = *d;
                return r;
            }
        }
        return r;
    case EX_ADD: {
        /* the terms of b and of every a[k] are collected first and each sum is built once:
         * adding one term at a time to a growing sum interns a new flattened sum per term
         * (T^2 work and memory for T terms; issue 18) */
        int nt = e->u.add.n, any = 0;
        LinRes **ts = xmalloc((size_t)nt * sizeof *ts);
        for (int i = 0; i < nt; i++) {
            ts[i] = lin_split(c, e->u.add.terms[i]);
            if (!ts[i]->ok) {
                free(ts);
                r->ok = 0;
                return r;
            }
            any |= ts[i]->dep;
        }
        if (!any) {
            free(ts);
            return r;
        }
        /* coefficient * term goes to ex_lincomb as the pair: a scaled sum is not built */
        Ex **v = xmalloc((size_t)(nt + 1) * sizeof *v);
        Num *cv = xmalloc((size_t)(nt + 1) * sizeof *cv);
        int nv = 0;
        v[nv] = ex_one;
        cv[nv++] = e->u.add.coef;
        for (int i = 0; i < nt; i++) {
            v[nv] = ts[i]->dep ? ts[i]->b : e->u.add.terms[i];
            cv[nv++] = e->u.add.coefs[i];
        }
        r->dep = 1;
        r->b = ex_lincomb(nv, v, cv);
        r->a = arena_alloc((size_t)c->n * sizeof *r->a);
        for (int k = 0; k < c->n; k++) {
            nv = 0;
            for (int i = 0; i < nt; i++)
                if (ts[i]->dep && ts[i]->a[k]) {
                    v[nv] = ts[i]->a[k];
                    cv[nv++] = e->u.add.coefs[i];
                }
            r->a[k] = nv ? ex_lincomb(nv, v, cv) : NULL;
        }
        free(v);
        free(cv);
        free(ts);
        return r;
    }
    case EX_MUL: {
        int which = -1;
        for (int i = 0; i < e->u.mul.n; i++) {
            LinRes *t = lin_split(c, e->u.mul.bases[i]);
            if (!t->ok) {
                r->ok = 0;
                return r;
            }
            if (t->dep) {
                if (which >= 0 || !num_is_one(e->u.mul.exps[i])) {
                    r->ok = 0;                      /* a product or power of unknowns */
                    return r;
                }
                which = i;
            }
        }
        if (which < 0)
            return r;
        /* the other factors in one product (not one partial product per factor) */
        int nm = e->u.mul.n;
        Ex **rb = xmalloc((size_t)nm * sizeof *rb);
        Num *rx = xmalloc((size_t)nm * sizeof *rx);
        int nr = 0;
        for (int i = 0; i < nm; i++)
            if (i != which) {
                rb[nr] = e->u.mul.bases[i];
                rx[nr++] = e->u.mul.exps[i];
            }
        Ex *rest = ex_monomial(e->u.mul.coef, nr, rb, rx);
        free(rb);
        free(rx);
        LinRes *t = lin_split(c, e->u.mul.bases[which]);
        r->dep = 1;
        r->a = arena_alloc((size_t)c->n * sizeof *r->a);
        for (int k = 0; k < c->n; k++)
            if (t->a[k])
                r->a[k] = ex_mul(rest, t->a[k]);
        r->b = ex_mul(rest, t->b);
        return r;
    }
    case EX_POW: case EX_FN: {
        /* linear only if no unknown is inside */
        Ex **kids = e->kind == EX_POW ? (Ex *[]){e->u.pow.base, e->u.pow.exp} : e->u.fn.args;
        int nk = e->kind == EX_POW ? 2 : e->u.fn.n;
        for (int i = 0; i < nk; i++) {
            LinRes *t = lin_split(c, kids[i]);
            if (!t->ok || t->dep) {
                r->ok = 0;
                return r;
            }
        }
        return r;
    }
    }
    return r;
}

struct LinSplit { LinCtx c; };

LinSplit *ex_linear_split_begin(int n, Sym **x)
{
    LinSplit *s = xcalloc(1, sizeof *s);
    s->c.n = n;
    s->c.x = x;
    return s;
}

int ex_linear_split_next(LinSplit *s, Ex *e, Ex **a, Ex **b)
{
    LinRes *r = lin_split(&s->c, e);
    if (!r->ok)
        return 0;
    for (int k = 0; k < s->c.n; k++)
        a[k] = r->dep && r->a[k] ? r->a[k] : ex_zero;
    *b = r->b;
    return 1;
}

void ex_linear_split_end(LinSplit *s)
{
    free(s->c.ids);
    free(s->c.res);
    free(s);
}

int ex_linear_split(Ex *e, int n, Sym **x, Ex **a, Ex **b)
{
    LinSplit *s = ex_linear_split_begin(n, x);
    int ok = ex_linear_split_next(s, e, a, b);
    ex_linear_split_end(s);
    return ok;
}
