/* sym/zprint.c - large responses with named subexpressions (language.md 11.1).
 *
 * How the z's are chosen.  A large response's expressions are walked once, depth
 * first, stopping at nodes named already (earlier z's are reused as they are); the walk
 * counts how often each node is an operand (its uses) and lists the nodes children
 * first.  Then, for each node in that order, the length of its text is computed from
 * its operands' lengths (sym/print.c counting, with the lengths of the operands from the
 * memo, so each node costs its own operands, not its written-out size), and:
 *   1. a node whose text would be longer than a line allows (limit less a margin for
 *      "-> (n) z12 = " and for a coefficient around it) gets its largest operands named,
 *      largest first, until it fits; when its operands are all short (a wide sum, say
 *      5,000 products), it is split instead: its operands in order, in parts of at most
 *      half a line, each part a z, and the node prints as the sum (product, min, max)
 *      of its parts;
 *   2. a node of at least `share` characters that is used twice (two operands of this
 *      response, or written out in an earlier large response) is named, so that no text
 *      of that size is written twice.
 * Every node that stays unnamed is therefore at most one line long, and every node of
 * `share` characters or more is written out once, so the transcript grows with the
 * number of nodes, not with the size of the expressions written out.  A z's line is
 * printed when it is named, in terms of the z's before it, so each z is defined before
 * its first use; nodes are named children first, so a z is built only from earlier
 * z's and the script's names.  Finally, when the response's line is still too long
 * (several coefficients), its largest coefficients are named.
 *
 * The memo of lengths is an overestimate once more nodes are named (a name is shorter
 * than the text it stands for), so it stays valid through the transcript until a z is
 * dropped (zp_redefined), which starts a new epoch. */
#include "zprint.h"

#include <stdlib.h>
#include <string.h>

enum {
    L_TOP = EX_PREC_COUNT,      /* the memo slot of a whole value (prec 0, top) */
    L_SLOTS,
    MARGIN = 100,               /* "-> (n) z12 = " and a coefficient around a node */
    MIN_NAMED = 24,             /* shorter operands are not named to shorten their parent, nor */
    NAMED_PART = 16,            /* ones shorter than a line / NAMED_PART: the parent is split */
};

typedef struct Ent {
    Ex *e;
    Ex *alias;                  /* the split form e prints as, or NULL */
    int z;                      /* e's z number, 0 if none */
    unsigned epoch;             /* len[] is from this epoch */
    unsigned stamp;             /* uses counted in this response */
    unsigned mark;              /* zp_redefined's walk */
    unsigned uses;
    unsigned known;             /* bit k: len[k] computed */
    unsigned char seen, has;    /* written out in an earlier large response; contains the symbol */
    uint32_t len[L_SLOTS];
} Ent;

enum { POOL = 4096 };

struct Zp {
    int limit, share, node_max;
    Ent **tab;                  /* open addressing by node id */
    size_t tabcap, nent;
    Ent **pools;
    int npools;
    int next;                   /* the next z number to try */
    char **names;               /* names[k]: the name of z number k (the script's names skipped) */
    int namecap;
    Ex **named;                 /* the nodes named, in order */
    int nnamed, namedcap, live;
    Ex **split;                 /* the nodes split (with an alias), in order */
    int nsplit, splitcap;
    Ex **virt;                  /* split parts and forms (malloc'd, freed with the context) */
    int nvirt, virtcap, vid;
    unsigned epoch, stamp, mark;
    int (*taken)(const char *name, void *ctx);
    void *tctx;
    ExTextHooks hooks;
    Ex *last;                   /* the node find() found last (the printer asks thrice) */
    Ent *last_ent;
    ZpEmit emit;
    void *ectx;
    int lines;                  /* lines printed by this response so far */
    int n0;                     /* the number of its first line */
};

/* ---- the memo ---- */

static size_t slot_of(const Ex *e, size_t cap)
{
    uint64_t h = (uint64_t)(int64_t)e->id * 0x9E3779B97F4A7C15ull;
    return (size_t)(h >> 17) & (cap - 1);
}

static Ent *find(Zp *z, Ex *e)
{
    if (e == z->last)
        return z->last_ent;
    if (!z->tabcap)
        return NULL;
    for (size_t i = slot_of(e, z->tabcap);; i = (i + 1) & (z->tabcap - 1)) {
        Ent *t = z->tab[i];
        if (!t || t->e == e) {
            if (t) {
                z->last = e;
                z->last_ent = t;
            }
            return t;
        }
    }
}

static void tab_insert(Ent **tab, size_t cap, Ent *t)
{
    size_t i = slot_of(t->e, cap);
    while (tab[i])
        i = (i + 1) & (cap - 1);
    tab[i] = t;
}

static Ent *get(Zp *z, Ex *e)
{
    Ent *t = find(z, e);
    if (t)
        return t;
    if (2 * (z->nent + 1) > z->tabcap) {
        size_t cap = z->tabcap ? 2 * z->tabcap : 1024;
        Ent **tab = calloc(cap, sizeof *tab);
        if (!tab)
            tab = xmalloc(cap * sizeof *tab), memset(tab, 0, cap * sizeof *tab);
        for (size_t i = 0; i < z->tabcap; i++)
            if (z->tab[i])
                tab_insert(tab, cap, z->tab[i]);
        free(z->tab);
        z->tab = tab;
        z->tabcap = cap;
    }
    if (z->nent % POOL == 0) {
        z->pools = xrealloc(z->pools, (size_t)(z->npools + 1) * sizeof *z->pools);
        z->pools[z->npools++] = xmalloc(POOL * sizeof(Ent));
    }
    t = &z->pools[z->nent / POOL][z->nent % POOL];
    z->nent++;
    memset(t, 0, sizeof *t);
    t->e = e;
    tab_insert(z->tab, z->tabcap, t);
    return t;
}

static int atom(const Ex *e) { return e->kind == EX_NUM || e->kind == EX_SYM; }

/* ---- the hooks of sym/print.c ---- */

static const char *hook_name(Ex *e, void *ctx)
{
    Zp *z = ctx;
    Ent *t = find(z, e);
    return t && t->z ? z->names[t->z] : NULL;
}

static Ex *hook_alias(Ex *e, void *ctx)
{
    Ent *t = find(ctx, e);
    return t ? t->alias : NULL;
}

static int slot_index(int prec, int top)
{
    if (top)
        return prec == 0 ? L_TOP : -1;
    return prec >= 0 && prec < EX_PREC_COUNT ? prec : -1;
}

static int hook_length(Ex *e, int prec, int top, size_t *len, void *ctx)
{
    Zp *z = ctx;
    Ent *t = find(z, e);
    int k = slot_index(prec, top);
    if (!t || t->epoch != z->epoch || k < 0)
        return 0;               /* not walked in this epoch: the printer walks it */
    if (k == L_TOP && e->kind != EX_ADD)
        k = 0;                  /* ' + ' only between the terms of a sum */
    if (!(t->known & 1u << k)) {
        size_t n = ex_text_length(e, prec, top, 1, &z->hooks, SIZE_MAX);
        t->len[k] = n > UINT32_MAX ? UINT32_MAX : (uint32_t)n;
        t->known |= 1u << k;
    }
    *len = t->len[k];
    return 1;
}

/* the length of e's text at (prec, top), with the names of now */
static size_t len_at(Zp *z, Ex *e, int prec, int top)
{
    size_t n;
    if (hook_length(e, prec, top, &n, z))
        return n;
    return ex_text_length(e, prec, top, 0, &z->hooks, SIZE_MAX);
}

/* ---- context ---- */

Zp *zp_new(void)
{
    Zp *z = xmalloc(sizeof *z);
    memset(z, 0, sizeof *z);
    z->next = 1;
    z->epoch = 1;
    z->hooks = (ExTextHooks){hook_name, hook_alias, hook_length, z};
    zp_set_limits(z, ZP_LIMIT, 200);
    return z;
}

void zp_set_limits(Zp *z, int limit, int share)
{
    z->limit = limit;
    z->share = share;
    z->node_max = limit > 4 * MARGIN ? limit - MARGIN : limit * 3 / 4;
    z->epoch++;
}

void zp_set_taken(Zp *z, int (*taken)(const char *name, void *ctx), void *ctx)
{
    z->taken = taken;
    z->tctx = ctx;
}

void zp_free(Zp *z)
{
    if (!z)
        return;
    for (int i = 0; i < z->npools; i++)
        free(z->pools[i]);
    free(z->pools);
    free(z->tab);
    for (int i = 0; i < z->namecap; i++)
        free(z->names[i]);
    free(z->names);
    free(z->named);
    free(z->split);
    for (int i = 0; i < z->nvirt; i++) {
        Ex *v = z->virt[i];
        if (v->kind == EX_ADD)
            free(v->u.add.terms), free(v->u.add.coefs);
        else if (v->kind == EX_MUL)
            free(v->u.mul.bases), free(v->u.mul.exps);
        else if (v->kind == EX_FN)
            free(v->u.fn.args);
        free(v);
    }
    free(z->virt);
    free(z);
}

int zp_count(const Zp *z) { return z->live; }

const char *zp_name_of(Zp *z, Ex *e) { return atom(e) ? NULL : hook_name(e, z); }

/* ---- naming ---- */

static int digits(long v)
{
    int d = 1;
    while (v >= 10)
        v /= 10, d++;
    return d;
}

/* the length of "-> (n) name = " */
static size_t prefix_len(int n, const char *name) { return 4 + (size_t)digits(n) + 2 + strlen(name) + 3; }

static void emit_line(Zp *z, const char *name, const char *text)
{
    z->emit(z->ectx, name, text);
    z->lines++;
}

/* names e (its text at most a line, with the names of now) and prints its line */
static void name_node(Zp *z, Ex *e)
{
    Ent *t = get(z, e);
    char name[32];
    int k;
    do {
        k = z->next++;
        snprintf(name, sizeof name, "z%d", k);
    } while (z->taken && z->taken(name, z->tctx));
    if (k >= z->namecap) {
        int cap = 2 * k + 16;
        z->names = xrealloc(z->names, (size_t)cap * sizeof *z->names);
        memset(z->names + z->namecap, 0, (size_t)(cap - z->namecap) * sizeof *z->names);
        z->namecap = cap;
    }
    size_t n = strlen(name) + 1;
    z->names[k] = memcpy(xmalloc(n), name, n);
    char *text = ex_text_hooked(e, EX_PREC_TOP, 1, 1, &z->hooks, NULL);
    t->z = k;
    if (z->nnamed == z->namedcap) {
        z->namedcap = z->namedcap ? 2 * z->namedcap : 64;
        z->named = xrealloc(z->named, (size_t)z->namedcap * sizeof *z->named);
    }
    z->named[z->nnamed++] = e;
    z->live++;
    emit_line(z, name, text);
    free(text);
}

/* ---- splitting a wide node ---- */

static Ex *virt_new(Zp *z, ExKind kind)
{
    Ex *v = xmalloc(sizeof *v);
    memset(v, 0, sizeof *v);
    v->kind = kind;
    v->id = --z->vid;           /* negative: never an interned node's id */
    if (z->nvirt == z->virtcap) {
        z->virtcap = z->virtcap ? 2 * z->virtcap : 16;
        z->virt = xrealloc(z->virt, (size_t)z->virtcap * sizeof *z->virt);
    }
    z->virt[z->nvirt++] = v;
    return v;
}

static size_t num_len(Num n)
{
    char t[64];
    if (n.flt)
        return n.text ? strlen(n.text) : (size_t)snprintf(t, sizeof t, "%.7G", n.f);
    return (size_t)(n.q == 1 ? snprintf(t, sizeof t, "%lld", (long long)n.p)
                             : snprintf(t, sizeof t, "%lld/%lld", (long long)n.p, (long long)n.q));
}

/* a bound on the length of operand i of e as it prints in e (with its separator) */
static size_t operand_bound(Zp *z, Ex *e, int i)
{
    Ex *pair[2];
    Ex *const *ops;
    ex_operands(e, pair, &ops);
    size_t own = len_at(z, ops[i], EX_PREC_TOP, 0);
    if (e->kind == EX_ADD)
        return own + num_len(e->u.add.coefs[i]) + 9;       /* " - " 3*x/4 (parentheses) */
    if (e->kind == EX_MUL)
        return own + num_len(e->u.mul.exps[i]) + 12;       /* "*" x^(3/4), "/(" ")" */
    return own + 1;
}

/* e's operands [a, b) as a node of e's kind */
static Ex *part(Zp *z, Ex *e, int a, int b)
{
    Ex *v = virt_new(z, e->kind);
    int n = b - a;
    if (e->kind == EX_ADD) {
        v->u.add.coef = num_int(0);
        v->u.add.n = n;
        v->u.add.terms = xmalloc((size_t)n * sizeof(Ex *));
        v->u.add.coefs = xmalloc((size_t)n * sizeof(Num));
        memcpy(v->u.add.terms, e->u.add.terms + a, (size_t)n * sizeof(Ex *));
        memcpy(v->u.add.coefs, e->u.add.coefs + a, (size_t)n * sizeof(Num));
    } else if (e->kind == EX_MUL) {
        v->u.mul.coef = num_int(1);
        v->u.mul.n = n;
        v->u.mul.bases = xmalloc((size_t)n * sizeof(Ex *));
        v->u.mul.exps = xmalloc((size_t)n * sizeof(Num));
        memcpy(v->u.mul.bases, e->u.mul.bases + a, (size_t)n * sizeof(Ex *));
        memcpy(v->u.mul.exps, e->u.mul.exps + a, (size_t)n * sizeof(Num));
    } else {
        v->u.fn.fn = e->u.fn.fn;
        v->u.fn.n = n;
        v->u.fn.args = xmalloc((size_t)n * sizeof(Ex *));
        memcpy(v->u.fn.args, e->u.fn.args + a, (size_t)n * sizeof(Ex *));
    }
    return v;
}

/* the node of e's kind whose operands are parts[0..n): a sum of parts, a product, min or max */
static Ex *whole(Zp *z, Ex *e, int n, Ex **parts)
{
    Ex *v = virt_new(z, e->kind);
    if (e->kind == EX_ADD) {
        v->u.add.coef = e->u.add.coef;
        v->u.add.n = n;
        v->u.add.terms = parts;
        v->u.add.coefs = xmalloc((size_t)n * sizeof(Num));
        for (int i = 0; i < n; i++)
            v->u.add.coefs[i] = num_int(1);
    } else if (e->kind == EX_MUL) {
        v->u.mul.coef = e->u.mul.coef;
        v->u.mul.n = n;
        v->u.mul.bases = parts;
        v->u.mul.exps = xmalloc((size_t)n * sizeof(Num));
        for (int i = 0; i < n; i++)
            v->u.mul.exps[i] = num_int(1);
    } else {
        v->u.fn.fn = e->u.fn.fn;
        v->u.fn.n = n;
        v->u.fn.args = parts;
    }
    return v;
}

static void process(Zp *z, Ex *e);

/* e's operands, in parts of at most half a line, each named; e prints as their sum
 * (product, min, max).  Returns 0 when e cannot be split. */
static int split(Zp *z, Ex *e, Ent *t)
{
    Ex *b = t->alias ? t->alias : e;
    int wide = b->kind == EX_ADD || b->kind == EX_MUL ||
               (b->kind == EX_FN && (b->u.fn.fn == FN_MIN || b->u.fn.fn == FN_MAX));
    Ex *pair[2];
    Ex *const *ops;
    int n = ex_operands(b, pair, &ops);
    if (!wide || n < 2)
        return 0;
    size_t cap = (size_t)z->node_max / 2;
    int *start = xmalloc((size_t)(n + 1) * sizeof *start), np = 0;
    size_t acc = 0;
    for (int i = 0; i < n; i++) {
        size_t k = operand_bound(z, b, i);
        if (i == 0 || acc + k > cap) {
            start[np++] = i;
            acc = 0;
        }
        acc += k;
    }
    if (np == 1) {              /* the bounds fit, the text does not: halve */
        start[np++] = n / 2;
    }
    start[np] = n;
    Ex **parts = xmalloc((size_t)np * sizeof *parts);
    for (int j = 0; j < np; j++) {
        if (start[j + 1] - start[j] == 1 && b->kind != EX_ADD && (b->kind != EX_MUL || num_is_one(b->u.mul.exps[start[j]]))) {
            parts[j] = ops[start[j]];          /* a lone factor or argument stands for itself */
            continue;
        }
        parts[j] = part(z, b, start[j], start[j + 1]);
        process(z, parts[j]);
        if (!get(z, parts[j])->z)
            name_node(z, parts[j]);
    }
    free(start);
    if (!t->alias) {
        if (z->nsplit == z->splitcap) {
            z->splitcap = z->splitcap ? 2 * z->splitcap : 16;
            z->split = xrealloc(z->split, (size_t)z->splitcap * sizeof *z->split);
        }
        z->split[z->nsplit++] = e;
    }
    t->alias = whole(z, b, np, parts);
    return 1;
}

/* ---- one node, children first ---- */

typedef struct Cand { Ex *e; size_t len; int i; } Cand;

static int cand_cmp(const void *a, const void *b)
{
    const Cand *x = a, *y = b;
    if (x->len != y->len)
        return x->len > y->len ? -1 : 1;
    return x->i - y->i;
}

/* names e's largest operands, or splits e, until e's text fits in a line */
static void shorten(Zp *z, Ex *e, Ent *t)
{
    for (;;) {
        size_t len = len_at(z, e, EX_PREC_TOP, 1);
        if (len <= (size_t)z->node_max)
            return;
        Ex *b = t->alias ? t->alias : e;
        Ex *pair[2];
        Ex *const *ops;
        int n = ex_operands(b, pair, &ops), nc = 0;
        Cand *c = xmalloc((size_t)(n ? n : 1) * sizeof *c);
        size_t min = (size_t)z->node_max / NAMED_PART > MIN_NAMED ? (size_t)z->node_max / NAMED_PART : MIN_NAMED;
        for (int i = 0; i < n; i++) {
            if (atom(ops[i]) || get(z, ops[i])->z)
                continue;
            size_t k = len_at(z, ops[i], EX_PREC_TOP, 0);
            if (k >= min)
                c[nc++] = (Cand){ops[i], k, i};
        }
        qsort(c, (size_t)nc, sizeof *c, cand_cmp);
        int named = 0;
        for (int i = 0; i < nc && len > (size_t)z->node_max; i++) {
            if (get(z, c[i].e)->z)              /* an operand twice */
                continue;
            name_node(z, c[i].e);
            named++;
            len = len > c[i].len - 8 ? len - (c[i].len - 8) : 0;    /* about: the next count says */
        }
        free(c);
        t->known = 0;
        if (!named && !split(z, e, t))
            return;                             /* cannot happen for the node kinds there are */
    }
}

static void process(Zp *z, Ex *e)
{
    Ent *t = get(z, e);
    t->epoch = z->epoch;
    t->known = 0;
    if (t->z)
        return;
    shorten(z, e, t);
    if ((t->uses >= 2 || t->seen) && len_at(z, e, EX_PREC_TOP, 0) >= (size_t)z->share)
        name_node(z, e);
}

/* ---- the walk ---- */

typedef struct Frame { Ex *e; int i; } Frame;
typedef struct Walk { Frame *st; int n, cap; Ex **order; size_t norder, ordercap; } Walk;

static int ops_of(Zp *z, Ex *e, Ex *pair[2], Ex *const **ops)
{
    Ent *t = find(z, e);
    return ex_operands(t && t->alias ? t->alias : e, pair, ops);
}

static void visit(Zp *z, Walk *w, Ex *e)
{
    if (atom(e))
        return;
    Ent *t = get(z, e);
    if (t->z)
        return;
    if (t->stamp == z->stamp) {
        t->uses++;
        return;
    }
    t->stamp = z->stamp;
    t->uses = 1;
    if (w->n == w->cap) {
        w->cap = w->cap ? 2 * w->cap : 64;
        w->st = xrealloc(w->st, (size_t)w->cap * sizeof *w->st);
    }
    w->st[w->n++] = (Frame){e, 0};
}

/* the nodes under e that are not named yet, children first, with their uses */
static void walk(Zp *z, Walk *w, Ex *root)
{
    visit(z, w, root);
    while (w->n) {
        Frame *f = &w->st[w->n - 1];
        Ex *pair[2];
        Ex *const *ops;
        int n = ops_of(z, f->e, pair, &ops);
        if (f->i < n) {
            Ex *c = ops[f->i++];
            visit(z, w, c);
            continue;
        }
        if (w->norder == w->ordercap) {
            w->ordercap = w->ordercap ? 2 * w->ordercap : 256;
            w->order = xrealloc(w->order, w->ordercap * sizeof *w->order);
        }
        w->order[w->norder++] = f->e;
        w->n--;
    }
}

/* ---- lines ---- */

typedef struct Item { const char *text; Ex *e; int prec, top; } Item;
struct ZpLine { Item *it; int n, cap; };

ZpLine *zp_line(void) { return arena_alloc(sizeof(ZpLine)); }

static void add_item(ZpLine *l, Item it)
{
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 8;
        Item *v = arena_alloc((size_t)cap * sizeof *v);
        if (l->n)
            memcpy(v, l->it, (size_t)l->n * sizeof *v);
        l->it = v;
        l->cap = cap;
    }
    l->it[l->n++] = it;
}

void zp_text(ZpLine *l, const char *s) { add_item(l, (Item){s, NULL, 0, 0}); }
void zp_value(ZpLine *l, Ex *e) { add_item(l, (Item){NULL, e, EX_PREC_TOP, 1}); }
void zp_factor(ZpLine *l, Ex *e) { add_item(l, (Item){NULL, e, EX_PREC_FACTOR, 0}); }

int zp_negative(Ex *e)
{
    return (e->kind == EX_NUM && num_sign(e->u.num) < 0) || (e->kind == EX_MUL && num_sign(e->u.mul.coef) < 0);
}

typedef struct Out { char *s; size_t n, cap; } Out;

static void out_put(Out *o, const char *s, size_t k)
{
    if (o->n + k + 1 > o->cap) {
        o->cap = 2 * (o->n + k + 1);
        o->s = xrealloc(o->s, o->cap);
    }
    memcpy(o->s + o->n, s, k);
    o->n += k;
    o->s[o->n] = 0;
}

/* the line's text with the hooks h (NULL: plain), malloc'd */
static char *render(ZpLine *l, const ExTextHooks *h)
{
    Out o = {0};
    out_put(&o, "", 0);
    for (int i = 0; i < l->n; i++) {
        Item *it = &l->it[i];
        if (it->text) {
            out_put(&o, it->text, strlen(it->text));
            continue;
        }
        size_t k;
        char *s = ex_text_hooked(it->e, it->prec, it->top, 0, h, &k);
        out_put(&o, s, k);
        free(s);
    }
    return o.s;
}

char *zp_plain(ZpLine *l)
{
    char *s = render(l, NULL);
    char *r = arena_strdup(s);
    free(s);
    return r;
}

/* the length of the line's value (plain: stops once it passes stop) */
static size_t line_len(Zp *z, ZpLine *l, const ExTextHooks *h, size_t stop)
{
    size_t n = 0;
    for (int i = 0; i < l->n && n <= stop; i++) {
        Item *it = &l->it[i];
        if (it->text)
            n += strlen(it->text);
        else if (h)
            n += len_at(z, it->e, it->prec, it->top);
        else
            n += ex_text_length(it->e, it->prec, it->top, 0, NULL, stop - n);
    }
    return n;
}

void zp_respond(Zp *z, int n, const char *name, ZpLine *l, ZpEmit emit, void *ctx)
{
    size_t limit = (size_t)z->limit, pre = prefix_len(n, name);
    if (pre + line_len(z, l, NULL, limit) <= limit) {
        char *s = render(l, NULL);      /* a response that fits: as it is, no z's */
        emit(ctx, name, s);
        free(s);
        return;
    }
    z->emit = emit;
    z->ectx = ctx;
    z->lines = 0;
    z->n0 = n;
    z->stamp++;
    Walk w = {0};
    for (int i = 0; i < l->n; i++)
        if (l->it[i].e)
            walk(z, &w, l->it[i].e);
    for (size_t i = 0; i < w.norder; i++)
        process(z, w.order[i]);
    /* the line itself: its largest expressions named until it fits */
    for (;;) {
        size_t len = prefix_len(n + z->lines, name) + line_len(z, l, &z->hooks, SIZE_MAX);
        if (len <= limit)
            break;
        Ex *best = NULL;
        size_t bl = 0;
        for (int i = 0; i < l->n; i++) {
            Ex *e = l->it[i].e;
            if (!e || atom(e) || get(z, e)->z)
                continue;
            size_t k = len_at(z, e, EX_PREC_TOP, 0);
            if (k > bl)
                best = e, bl = k;
        }
        if (!best || bl < 8)
            break;              /* only names and short texts left: cannot be shorter */
        name_node(z, best);
    }
    for (size_t i = 0; i < w.norder; i++) {
        Ent *t = get(z, w.order[i]);
        if (!t->z && t->epoch == z->epoch && len_at(z, w.order[i], EX_PREC_TOP, 0) >= (size_t)z->share)
            t->seen = 1;        /* written out once: named where it occurs again */
    }
    free(w.st);
    free(w.order);
    char *s = render(l, &z->hooks);
    emit(ctx, name, s);
    free(s);
    z->emit = NULL;
}

/* ---- definitions that change ---- */

/* Does e's text mention s?  (A walk over the nodes under e, each once per call.) */
static int mentions(Zp *z, Ex *root, Sym *s)
{
    if (root->kind == EX_SYM)
        return root->u.sym == s;
    if (atom(root))
        return 0;
    Walk w = {0};
    Ent *t = get(z, root);
    if (t->mark == z->mark)
        return t->has;
    t->mark = z->mark;
    t->has = 0;
    w.cap = 64;
    w.st = xmalloc((size_t)w.cap * sizeof *w.st);
    w.st[w.n++] = (Frame){root, 0};
    while (w.n) {
        Frame *f = &w.st[w.n - 1];
        Ex *pair[2];
        Ex *const *ops;
        int n = ops_of(z, f->e, pair, &ops);
        if (f->i < n) {
            Ex *c = ops[f->i++];
            if (c->kind == EX_SYM) {
                if (c->u.sym == s)
                    get(z, f->e)->has = 1;
                continue;
            }
            if (atom(c))
                continue;
            Ent *ct = get(z, c);
            if (ct->mark == z->mark) {
                if (ct->has)
                    get(z, f->e)->has = 1;
                continue;
            }
            ct->mark = z->mark;
            ct->has = 0;
            if (w.n == w.cap) {
                w.cap *= 2;
                w.st = xrealloc(w.st, (size_t)w.cap * sizeof *w.st);
            }
            w.st[w.n++] = (Frame){c, 0};
            continue;
        }
        int has = get(z, f->e)->has;
        w.n--;
        if (has && w.n)
            get(z, w.st[w.n - 1].e)->has = 1;
    }
    free(w.st);
    return get(z, root)->has;
}

void zp_redefined(Zp *z, Sym *s)
{
    if (!z->live)
        return;
    z->mark++;
    int dropped = 0;
    for (int i = 0; i < z->nnamed; i++) {
        Ent *t = get(z, z->named[i]);
        if (t->z && mentions(z, z->named[i], s)) {
            t->z = 0;
            z->live--;
            dropped++;
        }
    }
    if (!dropped)
        return;
    z->epoch++;                 /* the lengths counted those names */
    /* a split node whose parts lost their names is printed, and split again, as itself */
    for (int i = 0; i < z->nsplit; i++) {
        Ent *t = get(z, z->split[i]);
        if (!t->alias)
            continue;
        Ex *pair[2];
        Ex *const *ops;
        int n = ex_operands(t->alias, pair, &ops);
        for (int k = 0; k < n; k++)
            if (ops[k]->id < 0 && !get(z, ops[k])->z)
                t->alias = NULL;
    }
}
