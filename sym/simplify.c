/* sym/simplify.c - the simplification commands that reshape a canonical
 * expression without changing its value (language.md 7.9): Factor pulls the
 * common numeric and symbolic factors out of sums, Collect (FactorQuadratic)
 * groups the terms of a sum by their monomials in given variables.
 *
 * A number alone cannot be pulled out of a sum (numbers distribute over sums in
 * the canonical form: 2*(x + y) is 2*x + 2*y), so the numeric gcd goes out only
 * together with a symbolic factor: 2*x^2 + 4*x*y is 2*x*(x + 2*y).
 */
#include "expr.h"

#include <stdlib.h>
#include <string.h>

/* a memo by node id for one rewrite: nodes created during it are not memoised */
typedef struct Memo1 { Ex **v; int n; } Memo1;

static Ex **memo1_slot(Memo1 *m, Ex *e) { return e->id <= m->n ? &m->v[e->id] : NULL; }

static Memo1 memo1_new(void)
{
    Memo1 m = {NULL, ex_node_count()};
    m.v = xcalloc((size_t)m.n + 1, sizeof *m.v);
    return m;
}

/* the factors of a term of a sum (a product with coefficient 1, or a lone factor) */
static int nfac(Ex *t) { return t->kind == EX_MUL ? t->u.mul.n : 1; }
static Ex *fac(Ex *t, int i) { return t->kind == EX_MUL ? t->u.mul.bases[i] : t; }
static Num fexp(Ex *t, int i) { return t->kind == EX_MUL ? t->u.mul.exps[i] : num_int(1); }

static int find_base(Ex *t, Ex *b, Num *k)
{
    for (int i = 0; i < nfac(t); i++)
        if (fac(t, i) == b) {
            *k = fexp(t, i);
            return 1;
        }
    return 0;
}

/* {==== Factor ==== */

/* s (a sum) with its common factor pulled out, or s itself */
static Ex *factor_sum(Ex *s)
{
    int n = s->u.add.n;
    if (!num_is_zero(s->u.add.coef) || n < 2)
        return s;                                   /* a constant term shares no symbolic factor */
    Ex *t0 = s->u.add.terms[0];
    int nf = nfac(t0), nc = 0;
    Ex **cb = xmalloc((size_t)nf * sizeof *cb);
    Num *ck = xmalloc((size_t)nf * sizeof *ck);
    for (int f = 0; f < nf; f++) {
        Num k = fexp(t0, f), kmin = k;
        if (k.flt)
            continue;
        int sgn = num_sign(k), ok = 1;
        for (int i = 1; i < n && ok; i++) {
            Num ki;
            ok = find_base(s->u.add.terms[i], fac(t0, f), &ki) && !ki.flt && num_sign(ki) == sgn;
            /* the lowest power is common: x^2 + x^3 = x^2*(1 + x), x^-1 + x^-2 = (x + 1)/x^2 */
            if (ok && num_cmp(ki, kmin) < 0)
                kmin = ki;
        }
        if (ok) {
            cb[nc] = fac(t0, f);
            ck[nc++] = kmin;
        }
    }
    Ex *r = s;
    if (nc > 0) {
        /* the numeric gcd of the coefficients, negative when all of them are */
        Num g = s->u.add.coefs[0];
        int allneg = 1, flt = 0;
        for (int i = 0; i < n; i++) {
            Num c = s->u.add.coefs[i];
            flt |= c.flt;
            allneg &= num_sign(c) < 0;
            Num a = num_sign(c) < 0 ? num_neg(c) : c;
            g = i == 0 ? a : num_gcd(g, a);
        }
        for (int i = 0; i < n && !flt; i++)
            flt = !num_quotient_fits(s->u.add.coefs[i], g);     /* as good as a float: no gcd */
        if (flt)
            g = num_int(1);
        if (allneg)
            g = num_neg(g);
        Ex *common = ex_monomial(g, nc, cb, ck);
        Ex **terms = xmalloc((size_t)n * sizeof *terms);
        Num *coefs = xmalloc((size_t)n * sizeof *coefs);
        Num ig = num_inv(g);
        for (int i = 0; i < n; i++) {
            Num *nk = xmalloc((size_t)nc * sizeof *nk);
            for (int j = 0; j < nc; j++)
                nk[j] = num_neg(ck[j]);
            terms[i] = ex_mul(s->u.add.terms[i], ex_monomial(num_int(1), nc, cb, nk));
            coefs[i] = num_mul(s->u.add.coefs[i], ig);
            free(nk);
        }
        Ex *inner = ex_lincomb(n, terms, coefs);
        free(terms);
        free(coefs);
        r = ex_mul(common, inner);
    }
    free(cb);
    free(ck);
    return r;
}

static Ex *factor_rec(Memo1 *m, Ex *e);
static Ex *factor_op(void *m, Ex *e) { return factor_rec(m, e); }

static Ex *factor_rec(Memo1 *m, Ex *e)
{
    Ex **slot = memo1_slot(m, e);
    if (slot && *slot)
        return *slot;
    Ex *r = e;
    switch (e->kind) {
    case EX_NUM: case EX_SYM:
        return e;
    case EX_ADD: {
        int n = e->u.add.n;
        Ex **v = xmalloc((size_t)(n + 1) * sizeof *v);
        Num *c = xmalloc((size_t)(n + 1) * sizeof *c);
        for (int i = 0; i < n; i++) {
            v[i] = factor_rec(m, e->u.add.terms[i]);
            c[i] = e->u.add.coefs[i];
        }
        v[n] = ex_one;
        c[n] = e->u.add.coef;
        r = ex_lincomb(n + 1, v, c);
        free(v);
        free(c);
        if (r->kind == EX_ADD)
            r = factor_sum(r);
        break;
    }
    case EX_MUL:
    case EX_POW:
    case EX_FN:
        r = ex_map_operands(e, factor_op, m);
        break;
    }
    if (slot)
        *slot = r;
    return r;
}

Ex *ex_factor(Ex *e)
{
    Memo1 m = memo1_new();
    Ex *r = factor_rec(&m, e);
    free(m.v);
    return r;
}

/* }==== */

/* {==== Collect (FactorQuadratic) ==== */

typedef struct Vars { int n; Sym **v; } Vars;

static int is_var(Vars *vs, Ex *e)
{
    if (e->kind != EX_SYM)
        return 0;
    for (int i = 0; i < vs->n; i++)
        if (vs->v[i] == e->u.sym)
            return 1;
    return 0;
}

/* does e mention one of the variables (names are opaque here)? */
static int mentions(Vars *vs, Ex *e)
{
    switch (e->kind) {
    case EX_NUM: return 0;
    case EX_SYM: return is_var(vs, e);
    case EX_ADD:
        for (int i = 0; i < e->u.add.n; i++)
            if (mentions(vs, e->u.add.terms[i]))
                return 1;
        return 0;
    case EX_MUL:
        for (int i = 0; i < e->u.mul.n; i++)
            if (mentions(vs, e->u.mul.bases[i]))
                return 1;
        return 0;
    case EX_POW: return mentions(vs, e->u.pow.base) || mentions(vs, e->u.pow.exp);
    case EX_FN:
        for (int i = 0; i < e->u.fn.n; i++)
            if (mentions(vs, e->u.fn.args[i]))
                return 1;
        return 0;
    }
    return 0;
}

/* a list of monomials (c_i * t_i), for multiplying sums out */
typedef struct Terms { int n, cap; Ex **t; Num *c; } Terms;

static void terms_push(Terms *ts, Ex *t, Num c)
{
    if (ts->n == ts->cap) {
        ts->cap = ts->cap ? 2 * ts->cap : 8;
        ts->t = xrealloc(ts->t, (size_t)ts->cap * sizeof *ts->t);
        ts->c = xrealloc(ts->c, (size_t)ts->cap * sizeof *ts->c);
    }
    ts->t[ts->n] = t;
    ts->c[ts->n++] = c;
}

static void terms_free(Terms *ts)
{
    free(ts->t);
    free(ts->c);
}

/* the terms of e as a sum (a single term if it is not one) */
static void terms_of(Terms *ts, Ex *e, Num scale)
{
    if (e->kind == EX_ADD) {
        for (int i = 0; i < e->u.add.n; i++)
            terms_push(ts, e->u.add.terms[i], num_mul(scale, e->u.add.coefs[i]));
        if (!num_is_zero(e->u.add.coef))
            terms_push(ts, ex_one, num_mul(scale, e->u.add.coef));
    } else if (e->kind == EX_NUM) {
        terms_push(ts, ex_one, num_mul(scale, e->u.num));
    } else {
        terms_push(ts, e, scale);
    }
}

enum { MAX_EXPANDED = 20000 };

/* ts := ts * (the terms of f) */
static int terms_times(Terms *ts, Ex *f)
{
    Terms ft = {0}, out = {0};
    terms_of(&ft, f, num_int(1));
    if ((long)ts->n * ft.n > MAX_EXPANDED) {
        terms_free(&ft);
        return 0;
    }
    for (int i = 0; i < ts->n; i++)
        for (int j = 0; j < ft.n; j++)
            terms_push(&out, ex_mul(ts->t[i], ft.t[j]), num_mul(ts->c[i], ft.c[j]));
    terms_free(&ft);
    terms_free(ts);
    *ts = out;
    return 1;
}

/* c*e as a list of monomials, with the products of sums that mention the
 * variables multiplied out (and their integer powers up to 16) */
static void expand_in(Vars *vs, Terms *out, Ex *e, Num c)
{
    if (!mentions(vs, e)) {
        terms_of(out, e, c);
        return;
    }
    if (e->kind == EX_ADD) {
        for (int i = 0; i < e->u.add.n; i++)
            expand_in(vs, out, e->u.add.terms[i], num_mul(c, e->u.add.coefs[i]));
        if (!num_is_zero(e->u.add.coef))
            terms_push(out, ex_one, num_mul(c, e->u.add.coef));
        return;
    }
    if (e->kind != EX_MUL) {
        terms_push(out, e, c);
        return;
    }
    Terms ts = {0};
    terms_push(&ts, ex_one, num_mul(c, e->u.mul.coef));
    int ok = 1;
    for (int i = 0; i < e->u.mul.n && ok; i++) {
        Ex *b = e->u.mul.bases[i];
        Num k = e->u.mul.exps[i];
        if (b->kind == EX_ADD && mentions(vs, b) && num_is_int(k) && k.p >= 1 && k.p <= 16) {
            Terms bt = {0};
            expand_in(vs, &bt, b, num_int(1));
            Ex *bs = ex_lincomb(bt.n, bt.t, bt.c);
            terms_free(&bt);
            for (int64_t j = 0; j < k.p && ok; j++)
                ok = terms_times(&ts, bs);
        } else {
            ok = terms_times(&ts, ex_pow(b, ex_num(k)));
        }
    }
    if (!ok) {                                      /* too many terms: keep the product as it is */
        terms_free(&ts);
        terms_push(out, e, c);
        return;
    }
    for (int i = 0; i < ts.n; i++)
        terms_push(out, ts.t[i], ts.c[i]);
    terms_free(&ts);
}

Ex *ex_collect(Ex *e, int n, Sym **vars)
{
    Vars vs = {n, vars};
    Terms ts = {0};
    expand_in(&vs, &ts, e, num_int(1));
    /* group by the monomial in the variables, in order of first appearance */
    int ng = 0;
    Ex **keys = xmalloc((size_t)(ts.n + 1) * sizeof *keys);
    Terms *groups = xcalloc((size_t)ts.n + 1, sizeof *groups);
    for (int i = 0; i < ts.n; i++) {
        Ex *t = ts.t[i];
        int nf = nfac(t), nk = 0;
        Ex **kb = xmalloc((size_t)nf * sizeof *kb);
        Num *kk = xmalloc((size_t)nf * sizeof *kk);
        for (int f = 0; f < nf; f++)
            if (is_var(&vs, fac(t, f))) {
                kb[nk] = fac(t, f);
                kk[nk++] = fexp(t, f);
            }
        Ex *key = ex_monomial(num_int(1), nk, kb, kk);
        Ex *rest = ex_div(t, key);
        free(kb);
        free(kk);
        int g = 0;
        while (g < ng && keys[g] != key)
            g++;
        if (g == ng)
            keys[ng++] = key;
        terms_push(&groups[g], rest, ts.c[i]);
    }
    Ex **parts = xmalloc((size_t)(ng + 1) * sizeof *parts);
    for (int g = 0; g < ng; g++) {
        Ex *coef = ex_factor(ex_lincomb(groups[g].n, groups[g].t, groups[g].c));
        parts[g] = ex_mul(keys[g], coef);
        terms_free(&groups[g]);
    }
    Ex *r = ex_addv(ng, parts);
    free(parts);
    free(groups);
    free(keys);
    terms_free(&ts);
    return r;
}

/* }==== */
