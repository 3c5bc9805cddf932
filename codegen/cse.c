/* codegen/cse.c - common subexpressions, emitted once.  See cse.h.
 *
 * Counting: a node's count is the number of distinct parents (and roots) that
 * refer to it, each parent counted once however often it is used itself,
 * because every compound node is printed once in all: as a local of its own,
 * inside the one expression that uses it, or as the definition of a name.  A
 * base that C prints repeatedly (b^2 as b*b, b^-3 as 1/(b*b*b)) counts as
 * that many uses.  Every compound node with two or more uses becomes a local,
 * except a number times a symbol (2*x, -x): shorter to repeat than to name.
 * So each local is used at least twice and none is unused. */
#include "cse.h"

#include <stdlib.h>
#include <string.h>

typedef struct Info {
    int id;                     /* node id (0: empty slot) */
    int count;                  /* uses */
    int done;                   /* the locals under it are written */
    const char *name;           /* the identifier that now stands for it */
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

void cse_free(Cse *c)
{
    if (!c)
        return;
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

static int local(Cse *c, Ex *e)
{
    Info *in = info(c, e);
    return in->count >= 2 && !trivial(e);
}

static const char *node_name(Ex *e, void *ctx)
{
    Cse *c = ctx;
    return leaf(e) ? NULL : info(c, e)->name;
}

/* the printer passes our context to both callbacks: symbols go to the caller's */
static const char *sym_name(Sym *s, void *ctx)
{
    Cse *c = ctx;
    return c->sym_name(s, c->ctx);
}

static const char *to_c(Cse *c, Ex *e) { return ex_to_code_named(e, c->lang, sym_name, node_name, c); }

static void ensure(Cse *c, FILE *f, const char *indent, Ex *e, int self);

static void ensure_children(Cse *c, FILE *f, const char *indent, Ex *e)
{
    switch (e->kind) {
    case EX_ADD:
        for (int i = 0; i < e->u.add.n; i++)
            ensure(c, f, indent, e->u.add.terms[i], 1);
        break;
    case EX_MUL:
        for (int i = 0; i < e->u.mul.n; i++) {
            Ex *pf = call_factor(e->u.mul.bases[i], e->u.mul.exps[i]);
            ensure(c, f, indent, pf && pf != e ? pf : e->u.mul.bases[i], 1);
        }
        break;
    case EX_POW:
        ensure(c, f, indent, e->u.pow.base, 1);
        ensure(c, f, indent, e->u.pow.exp, 1);
        break;
    case EX_FN:
        for (int i = 0; i < e->u.fn.n; i++)
            ensure(c, f, indent, e->u.fn.args[i], 1);
        break;
    case EX_NUM: case EX_SYM:
        break;
    }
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
        ensure_children(c, f, indent, e);
    }
    if (self && local(c, e)) {
        const char *text = to_c(c, e);
        FILE *out = cse_stream(c, f);
        const char *id = c->local(c->lctx, out, indent, c->nlocals++, text);
        if (c->next)
            c->cur = c->next(c->next_ctx, out);
        info(c, e)->name = id;          /* info() may have moved the table */
    }
}

const char *cse_expr(Cse *c, FILE *f, const char *indent, Ex *e)
{
    ensure(c, f, indent, e, 1);
    if (!leaf(e) && info(c, e)->name)
        return info(c, e)->name;
    return to_c(c, e);
}

const char *cse_def(Cse *c, FILE *f, const char *indent, Ex *e, const char *id)
{
    ensure(c, f, indent, e, 0);
    if (leaf(e))
        return to_c(c, e);
    const char *r = info(c, e)->name ? info(c, e)->name : to_c(c, e);
    info(c, e)->name = id;
    return r;
}
