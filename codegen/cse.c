/* codegen/cse.c - common subexpressions, emitted once.  See cse.h.
 *
 * Counting: a node's count is the number of distinct parents (and roots) that
 * refer to it, each parent counted once however often it is used itself,
 * because every compound node is printed once in all: as a local of its own,
 * inside the one expression that uses it, or as the definition of a name.  A
 * base that C prints repeatedly (b^2 as b*b, b^-3 as 1/(b*b*b)) counts as
 * that many uses.  Every compound node with two or more uses becomes a local,
 * except a number times a symbol (2*x, -x): shorter to repeat than to name.
 * So each local is used at least twice and none is unused.
 *
 * Long sums and products: one of more than CSE_CHUNK operands (a flat sum of 20,000
 * terms that another tool wrote) is computed in parts, each a local of CSE_CHUNK
 * operands in the node's own order (the first part also takes its numeric
 * coefficient), and is then their sum (product), itself a local when it is used as an
 * operand; over CSE_CHUNK parts, the parts are grouped again.  gcc -O2 spent more than
 * 7 minutes on one C expression of 20,000 terms and takes seconds on 100 of 200; the
 * Octave and Python parsers choke on such expressions too. */
#include "cse.h"

#include <stdlib.h>
#include <string.h>

#include "base.h"

typedef struct Info {
    int id;                     /* node id (0: empty slot) */
    int count;                  /* uses */
    int done;                   /* the locals under it are written */
    const char *name;           /* the identifier that now stands for it */
    const char *split;          /* a long sum or product: the sum (product) of its parts */
} Info;

struct Cse {
    Info *v;
    size_t cap, n;
    const ExLang *lang;
    SymCNameFn sym_name;
    void *ctx;
    CseLocalFn local;
    void *lctx;
    int nlocals;
    CseNextFn next;             /* cse_set_next */
    void *next_ctx;
    FILE *cur;                  /* the stream next() last returned */
    CsePartFn part;             /* cse_set_part */
    void *part_ctx;
    int collect;                /* record the identifiers printed in ids */
    const char **ids;
    int nids, capids;
};

static Info *info(Cse *c, Ex *e)
{
    if (2 * (c->n + 1) > c->cap) {
        Cse g = *c;
        g.cap = c->cap ? 2 * c->cap : 256;
        g.v = xcalloc(g.cap, sizeof *g.v);
        g.n = 0;
        for (size_t i = 0; i < c->cap; i++)
            if (c->v[i].id) {
                size_t j = ((size_t)c->v[i].id * 2654435761u) & (g.cap - 1);
                while (g.v[j].id)
                    j = (j + 1) & (g.cap - 1);
                g.v[j] = c->v[i];
                g.n++;
            }
        free(c->v);
        *c = g;
    }
    size_t j = ((size_t)e->id * 2654435761u) & (c->cap - 1);
    for (; c->v[j].id; j = (j + 1) & (c->cap - 1))
        if (c->v[j].id == e->id)
            return &c->v[j];
    c->v[j].id = e->id;
    c->n++;
    return &c->v[j];
}

static int leaf(Ex *e) { return e->kind == EX_NUM || e->kind == EX_SYM; }

/* how often C prints base^k's base */
static int repeats(Num k)
{
    if (num_is_int(k) && (k.p == 2 || k.p == 3 || k.p == -2 || k.p == -3))
        return (int)(k.p < 0 ? -k.p : k.p);
    return 1;
}

/* A factor b^k that C prints as a call (sqrt(b), pow(b, 1.0/3), in a
 * denominator for k < 0) is shared as the node b^|k|, so that 1/sqrt(b) and
 * sqrt(b)*x use one local; NULL for factors printed as b or b*b*b. */
static Ex *call_factor(Ex *b, Num k)
{
    if (num_is_int(k) && k.p >= -3 && k.p <= 3)
        return NULL;
    return ex_pow(b, ex_num(num_sign(k) < 0 ? num_neg(k) : k));
}

Cse *cse_new(const ExLang *lang, SymCNameFn sym_name, void *ctx, CseLocalFn local, void *lctx)
{
    Cse *c = xcalloc(1, sizeof *c);
    c->lang = lang;
    c->sym_name = sym_name;
    c->ctx = ctx;
    c->local = local;
    c->lctx = lctx;
    return c;
}

void cse_set_part(Cse *c, CsePartFn part, void *ctx)
{
    c->part = part;
    c->part_ctx = ctx;
}

void cse_free(Cse *c)
{
    if (!c)
        return;
    free(c->ids);
    free(c->v);
    free(c);
}

int cse_nlocals(const Cse *c) { return c->nlocals; }

void cse_set_next(Cse *c, CseNextFn next, void *ctx)
{
    c->next = next;
    c->next_ctx = ctx;
    c->cur = NULL;
}

FILE *cse_stream(Cse *c, FILE *f) { return c->cur ? c->cur : f; }

FILE *cse_next(Cse *c, FILE *f)
{
    FILE *out = cse_stream(c, f);
    if (c->next)
        c->cur = out = c->next(c->next_ctx, out);
    return out;
}

static void count(Cse *c, Ex *e, int times)
{
    if (leaf(e))
        return;
    Info *in = info(c, e);
    int first = in->count == 0;
    in->count += times;
    if (!first)
        return;
    switch (e->kind) {
    case EX_ADD:
        for (int i = 0; i < e->u.add.n; i++)
            count(c, e->u.add.terms[i], 1);
        break;
    case EX_MUL:
        for (int i = 0; i < e->u.mul.n; i++) {
            Ex *pf = call_factor(e->u.mul.bases[i], e->u.mul.exps[i]);
            if (pf && pf != e)
                count(c, pf, 1);
            else
                count(c, e->u.mul.bases[i], repeats(e->u.mul.exps[i]));
        }
        break;
    case EX_POW:
        count(c, e->u.pow.base, 1);
        count(c, e->u.pow.exp, 1);
        break;
    case EX_FN:
        for (int i = 0; i < e->u.fn.n; i++)
            count(c, e->u.fn.args[i], 1);
        break;
    case EX_NUM: case EX_SYM:
        break;
    }
}

void cse_use(Cse *c, Ex *e) { count(c, e, 1); }

/* a number times a lone symbol: 2*x, -x, x/2 */
static int trivial(Ex *e)
{
    return e->kind == EX_MUL && e->u.mul.n == 1 && num_is_int(e->u.mul.exps[0]) && e->u.mul.exps[0].p == 1
           && leaf(e->u.mul.bases[0]);
}

/* a sum or product computed in parts */
static int big(const Ex *e)
{
    return (e->kind == EX_ADD && e->u.add.n > CSE_CHUNK) || (e->kind == EX_MUL && e->u.mul.n > CSE_CHUNK);
}

static int local(Cse *c, Ex *e)
{
    Info *in = info(c, e);
    return big(e) || (in->count >= 2 && !trivial(e));
}

/* an identifier printed, once each, while c->collect */
static const char *collect(Cse *c, const char *id)
{
    if (!c->collect || !id)
        return id;
    for (int i = 0; i < c->nids; i++)
        if (c->ids[i] == id || !strcmp(c->ids[i], id))
            return id;
    if (c->nids == c->capids) {
        c->capids = c->capids ? 2 * c->capids : 64;
        c->ids = xrealloc(c->ids, (size_t)c->capids * sizeof *c->ids);
    }
    c->ids[c->nids++] = id;
    return id;
}

static const char *node_name(Ex *e, void *ctx)
{
    Cse *c = ctx;
    return leaf(e) ? NULL : collect(c, info(c, e)->name);
}

/* the printer passes our context to both callbacks: symbols go to the caller's */
static const char *sym_name(Sym *s, void *ctx)
{
    Cse *c = ctx;
    return collect(c, c->sym_name(s, c->ctx));
}

static const char *to_c(Cse *c, Ex *e) { return ex_to_code_named(e, c->lang, sym_name, node_name, c); }

static void ensure(Cse *c, FILE *f, const char *indent, Ex *e, int self);
static void ensure_operand(Cse *c, FILE *f, const char *indent, Ex *e, int i);

/* write a local of value text; its identifier */
static const char *write_local(Cse *c, FILE *f, const char *indent, const char *text)
{
    FILE *out = cse_stream(c, f);
    const char *id = c->local(c->lctx, out, indent, c->nlocals++, text);
    if (c->next)
        c->cur = c->next(c->next_ctx, out);
    return id;
}

/* big e's parts as locals, each after the locals its operands need (so that a local lives
 * for a part or two, not across all: gcc's register allocator took minutes over 20,000 live
 * locals); the text of their sum or product */
static const char *split_parts(Cse *c, FILE *f, const char *indent, Ex *e)
{
    int add = e->kind == EX_ADD, n = add ? e->u.add.n : e->u.mul.n;
    int np = (n + CSE_CHUNK - 1) / CSE_CHUNK;
    const char **ids = xcalloc((size_t)np, sizeof *ids);
    for (int k = 0; k < np; k++) {
        int off = k * CSE_CHUNK, len = n - off < CSE_CHUNK ? n - off : CSE_CHUNK;
        for (int i = off; i < off + len; i++)
            ensure_operand(c, f, indent, e, i);
        Ex *p = add ? ex_lincomb(len, e->u.add.terms + off, e->u.add.coefs + off)
                    : ex_monomial(num_int(1), len, e->u.mul.bases + off, e->u.mul.exps + off);
        if (k == 0)
            p = add ? ex_add(ex_num(e->u.add.coef), p) : ex_mul(ex_num(e->u.mul.coef), p);
        const char *id = leaf(p) ? NULL : info(c, p)->name;     /* the same node written before */
        if (!id) {
            c->collect = 1;
            c->nids = 0;
            const char *t = to_c(c, p);
            c->collect = 0;
            const char *call = c->part ? c->part(c->part_ctx, t, c->nids, c->ids) : NULL;
            id = write_local(c, f, indent, call ? call : t);
            if (!leaf(p))
                info(c, p)->name = id;
        }
        ids[k] = id;
    }
    const char *op = add ? " + " : "*";
    size_t lop = strlen(op);
    for (;;) {
        /* the sum (product) of the parts np[k0 .. k1) */
        int ng = (np + CSE_CHUNK - 1) / CSE_CHUNK;
        for (int g = 0; g < ng; g++) {
            int k0 = g * CSE_CHUNK, k1 = k0 + CSE_CHUNK < np ? k0 + CSE_CHUNK : np;
            size_t len = 1;
            for (int k = k0; k < k1; k++)
                len += strlen(ids[k]) + lop;
            char *t = arena_alloc(len), *q = t;
            for (int k = k0; k < k1; k++) {
                if (k > k0) {
                    memcpy(q, op, lop);
                    q += lop;
                }
                size_t l = strlen(ids[k]);
                memcpy(q, ids[k], l);
                q += l;
            }
            *q = 0;
            if (np <= CSE_CHUNK) {
                free(ids);
                return t;
            }
            ids[g] = write_local(c, f, indent, t);
        }
        np = ng;
    }
}

/* write the locals under e's operand i */
static void ensure_operand(Cse *c, FILE *f, const char *indent, Ex *e, int i)
{
    switch (e->kind) {
    case EX_ADD:
        ensure(c, f, indent, e->u.add.terms[i], 1);
        break;
    case EX_MUL: {
        Ex *pf = call_factor(e->u.mul.bases[i], e->u.mul.exps[i]);
        ensure(c, f, indent, pf && pf != e ? pf : e->u.mul.bases[i], 1);
        break;
    }
    case EX_POW:
        ensure(c, f, indent, i ? e->u.pow.exp : e->u.pow.base, 1);
        break;
    case EX_FN:
        ensure(c, f, indent, e->u.fn.args[i], 1);
        break;
    case EX_NUM: case EX_SYM:
        break;
    }
}

static int noperands(const Ex *e)
{
    switch (e->kind) {
    case EX_ADD: return e->u.add.n;
    case EX_MUL: return e->u.mul.n;
    case EX_POW: return 2;
    case EX_FN: return e->u.fn.n;
    case EX_NUM: case EX_SYM: break;
    }
    return 0;
}

/* write the locals under e (and e itself, if self and it is one), children first */
static void ensure(Cse *c, FILE *f, const char *indent, Ex *e, int self)
{
    if (leaf(e))
        return;
    Info *in = info(c, e);
    if (in->name || (in->done && (!self || !local(c, e))))
        return;
    if (!in->done) {
        in->done = 1;
        if (big(e)) {
            const char *t = split_parts(c, f, indent, e);
            info(c, e)->split = t;      /* info() may have moved the table */
        } else {
            for (int i = 0, n = noperands(e); i < n; i++)
                ensure_operand(c, f, indent, e, i);
        }
    }
    if (self && local(c, e)) {
        in = info(c, e);
        const char *id = write_local(c, f, indent, in->split ? in->split : to_c(c, e));
        info(c, e)->name = id;
    }
}

/* e's text once its locals are written */
static const char *text_of(Cse *c, Ex *e)
{
    if (leaf(e))
        return to_c(c, e);
    Info *in = info(c, e);
    return in->name ? in->name : in->split ? in->split : to_c(c, e);
}

const char *cse_expr(Cse *c, FILE *f, const char *indent, Ex *e)
{
    /* a long sum printed once is the sum of its parts, without a local of its own */
    ensure(c, f, indent, e, !(big(e) && info(c, e)->count <= 1));
    return text_of(c, e);
}

const char *cse_def(Cse *c, FILE *f, const char *indent, Ex *e, const char *id)
{
    ensure(c, f, indent, e, 0);
    const char *r = text_of(c, e);
    if (!leaf(e))
        info(c, e)->name = id;
    return r;
}
