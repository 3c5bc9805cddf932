/* codegen/hoist.c - constant parts of expressions as parameters.  See hoist.h.
 *
 * A node is constant when it holds only numbers, constants (SYM_CONST, which includes
 * the parameters) and pi.  hoist() walks the DAG once (memo by node id):
 *   - a constant node that is not a leaf becomes a parameter;
 *   - a product keeps its factors that are not constant, rewritten, and its constant
 *     ones with the magnitude of its number become one parameter when that saves a
 *     multiplication (two items or more: 20*m*L^2 is four, -m is one);
 *   - in a sum, the constant terms together become one parameter the same way, and
 *     each product term is split as above with its coefficient's magnitude in the
 *     parameter and its sign kept, so that m*g*x and -m*g*y share mg_k1 = m*g.
 * Assigned names (SYM_NAME) are not looked through: they stay locals of their own. */
#include "hoist.h"

#include <stdio.h>
#include <stdlib.h>

#include "base.h"

typedef struct Slot {
    int id;                     /* node id, 0: empty */
    signed char konst;          /* -1 unknown, 0, 1 */
    Ex *h;                      /* the rewritten node, once known */
} Slot;

struct Hoist {
    Slot *v;
    size_t cap, n;
    PtrVec syms, vals;          /* the parameters, in order of creation */
    PtrVec late;                /* constants excluded (hoist_exclude) */
    long saved;                 /* operations the parameters save (hoist_saved) */
    int off;                    /* hoist_exclude_all */
    Slot *pv;                   /* value node id -> index + 1 (in h as an int) */
    size_t pcap, pn;
};

static Slot *slot_in(Slot **tab, size_t *cap, size_t *n, int id)
{
    if (2 * (*n + 1) > *cap) {
        size_t ncap = *cap ? 2 * *cap : 256;
        Slot *nv = xcalloc(ncap, sizeof *nv);
        for (size_t i = 0; i < *cap; i++)
            if ((*tab)[i].id) {
                size_t j = ((size_t)(*tab)[i].id * 2654435761u) & (ncap - 1);
                while (nv[j].id)
                    j = (j + 1) & (ncap - 1);
                nv[j] = (*tab)[i];
            }
        free(*tab);
        *tab = nv;
        *cap = ncap;
    }
    size_t j = ((size_t)id * 2654435761u) & (*cap - 1);
    for (; (*tab)[j].id; j = (j + 1) & (*cap - 1))
        if ((*tab)[j].id == id)
            return &(*tab)[j];
    (*tab)[j].id = id;
    (*tab)[j].konst = -1;
    (*tab)[j].h = NULL;
    (*n)++;
    return &(*tab)[j];
}

static Slot *slot(Hoist *h, Ex *e) { return slot_in(&h->v, &h->cap, &h->n, e->id); }

Hoist *hoist_new(void) { return xcalloc(1, sizeof(Hoist)); }

void hoist_free(Hoist *h)
{
    if (!h)
        return;
    free(h->v);
    free(h->pv);
    free(h);                    /* syms and vals are in the arena (vec_push) */
}

void hoist_exclude(Hoist *h, Sym *s) { vec_push(&h->late, s); }
void hoist_exclude_all(Hoist *h) { h->off = 1; }

int hoist_count(const Hoist *h) { return h->syms.n; }
long hoist_saved(const Hoist *h) { return h->saved; }
Sym *hoist_sym(const Hoist *h, int k) { return h->syms.v[k]; }
Ex *hoist_value(const Hoist *h, int k) { return h->vals.v[k]; }

static int konst(Hoist *h, Ex *e)
{
    if (e->kind == EX_NUM)
        return 1;
    if (e->kind == EX_SYM) {
        for (int i = 0; i < h->late.n; i++)
            if (h->late.v[i] == e->u.sym)
                return 0;
        return e->u.sym->kind == SYM_CONST || e->u.sym->kind == SYM_PI;
    }
    Slot *s = slot(h, e);
    if (s->konst >= 0)
        return s->konst;
    int k = 1;
    Ex *pair[2];
    Ex *const *ops;
    int n = ex_operands(e, pair, &ops);
    for (int i = 0; i < n && k; i++)
        k = konst(h, ops[i]);
    s = slot(h, e);             /* the table may have grown */
    s->konst = (signed char)k;
    return k;
}

/* the parameter that stands for the constant node e */
static Ex *param(Hoist *h, Ex *e)
{
    if (e->kind == EX_NUM || e->kind == EX_SYM)
        return e;
    Slot *s = slot_in(&h->pv, &h->pcap, &h->pn, e->id);
    if (!s->h) {
        char name[32];
        snprintf(name, sizeof name, "mg_k%d", h->syms.n + 1);
        Sym *p = sym_new(arena_strdup(name), SYM_CONST, 0, NULL);
        vec_push(&h->syms, p);
        vec_push(&h->vals, e);
        s->h = ex_sym(p);
    }
    return s->h;
}

/* multiplications a constant factor b^k costs when printed (L^2 is L*L) */
static int weight(Num k)
{
    if (num_is_int(k) && k.p >= -3 && k.p <= 3)
        return (int)(k.p < 0 ? -k.p : k.p);
    return 1;
}

static Num num_abs(Num a) { return num_sign(a) < 0 ? num_neg(a) : a; }

static Ex *rewrite(Hoist *h, Ex *e);

/* coef * e (e a product) with its constant part as one parameter when that pays:
 * returns the product without its number, and *left the number that is left (the sign,
 * or the whole coefficient when nothing was hoisted) */
static Ex *split_product(Hoist *h, Ex *e, Num coef, Num *left)
{
    int n = e->u.mul.n;
    Num c = num_mul(coef, e->u.mul.coef);
    int items = !num_is_one(num_abs(c));
    for (int i = 0; i < n; i++)
        if (konst(h, e->u.mul.bases[i]))
            items += weight(e->u.mul.exps[i]);
    Ex **b = xmalloc((size_t)(n + 1) * sizeof *b);
    Num *k = xmalloc((size_t)(n + 1) * sizeof *k);
    int m = 0;
    Ex *res;
    if (items >= 2) {
        Ex **cb = xmalloc((size_t)n * sizeof *cb);
        Num *ck = xmalloc((size_t)n * sizeof *ck);
        int cn = 0;
        for (int i = 0; i < n; i++) {
            if (konst(h, e->u.mul.bases[i])) {
                cb[cn] = e->u.mul.bases[i];
                ck[cn++] = e->u.mul.exps[i];
            } else {
                b[m] = rewrite(h, e->u.mul.bases[i]);
                k[m++] = e->u.mul.exps[i];
            }
        }
        b[m] = param(h, ex_monomial(num_abs(c), cn, cb, ck));
        h->saved += items - 1;
        k[m++] = num_int(1);
        res = ex_monomial(num_int(1), m, b, k);
        *left = num_int(num_sign(c) < 0 ? -1 : 1);
        free(cb);
        free(ck);
    } else {
        for (int i = 0; i < n; i++) {
            b[m] = rewrite(h, e->u.mul.bases[i]);
            k[m++] = e->u.mul.exps[i];
        }
        res = ex_monomial(num_int(1), m, b, k);
        *left = c;
    }
    free(b);
    free(k);
    return res;
}

static Ex *rewrite_add(Hoist *h, Ex *e)
{
    int n = e->u.add.n;
    Ex **t = xmalloc((size_t)(n + 1) * sizeof *t);
    Num *k = xmalloc((size_t)(n + 1) * sizeof *k);
    Ex **ct = xmalloc((size_t)(n + 1) * sizeof *ct);
    Num *ck = xmalloc((size_t)(n + 1) * sizeof *ck);
    int m = 0, cn = 0, items = 0;
    for (int i = 0; i < n; i++) {
        Ex *term = e->u.add.terms[i];
        Num c = e->u.add.coefs[i];
        if (konst(h, term)) {
            ct[cn] = term;
            ck[cn++] = c;
            items += 1 + !num_is_one(num_abs(c)) + (term->kind != EX_SYM && term->kind != EX_NUM);
        } else if (term->kind == EX_MUL) {
            Num left;
            t[m] = split_product(h, term, c, &left);
            k[m++] = left;
        } else {
            t[m] = rewrite(h, term);
            k[m++] = c;
        }
    }
    Ex *res = ex_lincomb(m, t, k);
    if (cn) {
        Ex *sum = ex_add(ex_lincomb(cn, ct, ck), ex_num(e->u.add.coef));
        int pays = items >= 2 || !num_is_zero(e->u.add.coef);
        if (pays)
            h->saved += items - 1 + !num_is_zero(e->u.add.coef);
        res = ex_add(res, pays ? param(h, sum) : sum);
    } else if (!num_is_zero(e->u.add.coef)) {
        res = ex_add(res, ex_num(e->u.add.coef));
    }
    free(t);
    free(k);
    free(ct);
    free(ck);
    return res;
}

static Ex *rewrite_op(void *h, Ex *e) { return rewrite(h, e); }

static Ex *rewrite(Hoist *h, Ex *e)
{
    if (e->kind == EX_NUM || e->kind == EX_SYM)
        return e;
    Slot *s = slot(h, e);
    if (s->h)
        return s->h;
    Ex *r = e;
    if (konst(h, e)) {
        r = param(h, e);
        h->saved++;
    } else {
        switch (e->kind) {
        case EX_ADD:
            r = rewrite_add(h, e);
            break;
        case EX_MUL: {
            Num left;
            Ex *p = split_product(h, e, num_int(1), &left);
            r = ex_mul(ex_num(left), p);
            break;
        }
        case EX_POW:
        case EX_FN:
            r = ex_map_operands(e, rewrite_op, h);
            break;
        case EX_NUM:
        case EX_SYM:
            r = e;
            break;
        }
    }
    slot(h, e)->h = r;
    return r;
}

Ex *hoist(Hoist *h, Ex *e) { return e && !h->off ? rewrite(h, e) : e; }
