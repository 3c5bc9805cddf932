/* sym/expr.c - interning and the canonical constructors of sums, products,
 * powers and functions.  See expr.h.
 *
 * Representation.  Every node lives in one open-addressing intern table keyed
 * by (kind, child ids, number bits); a constructor builds a temporary node on
 * the stack, and intern() returns the existing equal node or copies it into the
 * arena with the next creation id.  Pointer equality is structural equality.
 *
 * Invariants of the canonical form (checked node by node in -DMGC_DEBUG builds
 * by ex_check_node, sym/expr_check.h):
 *   ADD  coef + sum coefs[i]*terms[i]; n >= 1, and n >= 2 when coef is 0; terms
 *        sorted by strictly increasing id (so like terms are merged); no term is
 *        a number or a sum; a product term has the exact coefficient 1; no
 *        coefficient is 0; a zero constant is the exact 0.
 *   MUL  coef * prod bases[i]^exps[i]; n >= 1; bases sorted by strictly
 *        increasing id; exponents non-zero and never integral floats; coef is
 *        non-zero; not a lone base^1 with coefficient exactly 1; not c*(sum)^1
 *        alone (numbers distribute over sums).  A numeric base is an exact
 *        number with an exponent strictly between 0 and 1 that does not fold
 *        (a negative base keeps its root: (-8)^(1/3) is not -2); a positive
 *        base is an integer and not a perfect power (2^(3/2) is 2*2^(1/2),
 *        (1/2)^(1/2) is 2^(1/2)/2, 4^(1/3) is 2^(2/3)); beside a float
 *        coefficient there is none (0.25*2^(1/2) is 0.3535534).  A
 *        product base has a non-integer exponent that does not combine (no sign
 *        is assumed: (x^2)^(1/2), (x*y)^(1/2) and (-x)^(1/2) stay as they are).
 *        A sum as a base is primitive: exact coefficients with gcd 1 (their
 *        content goes to the coefficient: (x/2 + 3/2)*y is (x + 3)*y/2), and
 *        its first coefficient is positive when the exponent is an integer.
 *        The flag trig2 marks sin(u)^k and cos(u)^k factors (derived data).
 *   POW  base^exp with a non-numeric exponent; the base is not 1.
 *   FN   odd functions of a negative argument are folded (sin(-x) = -sin(x)),
 *        even ones too (cos(-x) = cos(x)); min and max have sorted, distinct
 *        arguments; functions of exact numbers fold only when the result is
 *        exact (sin(0), cos(pi/3), floor(7/2)).
 * Floats keep the text they were written with, for printing (a number node's
 * identity includes that text; coefficients compare by value); 1.0*x is a
 * product with the float coefficient 1.0 and stays one.  0^0 is 1 (as C's pow),
 * 0^-k sets the division-by-zero flag, and -0.0 is 0.0.
 *
 * Sums also collapse k*R*sin(u)^2 + k*R*cos(u)^2 to k*R (sin^2 + cos^2 = 1),
 * looking for the pair without building anything unless it is there.
 */
#include "expr.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "expr_check.h"

Ex *ex_zero, *ex_one;

/* ---- the intern table: open addressing, grown at load 1/2; the hash is
 * stored beside each pointer, so a probe touches one cache line ---- */

typedef struct Slot { uint64_t hash; Ex *e; } Slot;    /* the hash beside the node: probes touch one line */
static Slot *table;
static size_t table_cap, table_n;
static int next_id = 1;

int ex_node_count(void) { return next_id - 1; }

static long budget_end;         /* ex_node_budget: the first node id over the budget, 0: none */
static int budget_spent;

void ex_node_budget(long n)
{
    if (budget_spent)
        ex_defs_changed();          /* nor what was computed while they were spent */
    budget_end = n < 0 ? 0 : next_id + n;
    budget_spent = 0;
}

int ex_budget_spent(void) { return budget_spent; }

static int trial;                /* ex_budget_try: the outer budget, and what the trial charged */
static long trial_outer_end, trial_charged;
static int trial_outer_spent;

void ex_budget_try(long n)
{
    trial = 1;
    trial_outer_end = budget_end;
    trial_outer_spent = budget_spent;
    trial_charged = 0;
    long end = next_id + n;
    if (!budget_end || end < budget_end)
        budget_end = end;
}

int ex_budget_try_end(void)
{
    int spent = budget_spent;
    trial = 0;
    budget_end = trial_outer_end ? trial_outer_end - trial_charged : 0;
    budget_spent = trial_outer_spent || (budget_end && next_id >= budget_end);
    if (spent)
        ex_defs_changed();          /* nor what was computed while the trial's were spent */
    return spent;
}

void ex_budget_charge(long n)
{
    if (trial)
        trial_charged += n;
    if (!budget_end || budget_spent)
        return;
    budget_end -= n;
    if (next_id >= budget_end) {
        ex_defs_changed();          /* as when a constructor finds the budget spent */
        budget_spent = 1;
    }
}

static uint64_t mix(uint64_t h, uint64_t v)
{
    h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    return h;
}

static uint64_t num_hash(Num n)
{
    if (n.flt) {
        uint64_t bits;
        double f = n.f == 0 ? 0.0 : isnan(n.f) ? NAN : n.f;   /* -0 and 0 are one number, and all nans */
        memcpy(&bits, &f, sizeof bits);
        return mix(0xf1, bits);
    }
    return mix(mix(0x4a, (uint64_t)n.p), (uint64_t)n.q);
}

static uint64_t node_hash_raw(const Ex *e);

/* the table index comes from the low bits: finish with a full avalanche (splitmix64) */
static uint64_t avalanche(uint64_t h)
{
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ull;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebull;
    h ^= h >> 31;
    return h;
}

static uint64_t node_hash(const Ex *e)
{
    return avalanche(node_hash_raw(e));
}

static uint64_t node_hash_raw(const Ex *e)
{
    uint64_t h = mix(0x51ed270b27a1d3f5ull, (uint64_t)e->kind);
    switch (e->kind) {
    case EX_NUM:        /* a float as written is its own node: 2.0 and 2. print as typed */
        return mix(mix(h, num_hash(e->u.num)), e->u.num.text ? hash_bytes(e->u.num.text, strlen(e->u.num.text), 7) : 0);
    case EX_SYM: return mix(h, (uint64_t)e->u.sym->id);
    case EX_ADD:
        h = mix(h, num_hash(e->u.add.coef));
        for (int i = 0; i < e->u.add.n; i++)
            h = mix(mix(h, (uint64_t)e->u.add.terms[i]->id), num_hash(e->u.add.coefs[i]));
        return h;
    case EX_MUL:
        h = mix(h, num_hash(e->u.mul.coef));
        for (int i = 0; i < e->u.mul.n; i++)
            h = mix(mix(h, (uint64_t)e->u.mul.bases[i]->id), num_hash(e->u.mul.exps[i]));
        return h;
    case EX_POW: return mix(mix(h, (uint64_t)e->u.pow.base->id), (uint64_t)e->u.pow.exp->id);
    case EX_FN:
        h = mix(h, (uint64_t)e->u.fn.fn);
        for (int i = 0; i < e->u.fn.n; i++)
            h = mix(h, (uint64_t)e->u.fn.args[i]->id);
        return h;
    }
    unreachable();
}

static int node_eq(const Ex *a, const Ex *b)
{
    if (a->kind != b->kind)
        return 0;
    switch (a->kind) {
    case EX_NUM:
        if (!num_eq(a->u.num, b->u.num) || !a->u.num.text != !b->u.num.text)
            return 0;
        return !a->u.num.text || strcmp(a->u.num.text, b->u.num.text) == 0;
    case EX_SYM: return a->u.sym == b->u.sym;
    case EX_ADD:
        if (a->u.add.n != b->u.add.n || !num_eq(a->u.add.coef, b->u.add.coef))
            return 0;
        for (int i = 0; i < a->u.add.n; i++)
            if (a->u.add.terms[i] != b->u.add.terms[i] || !num_eq(a->u.add.coefs[i], b->u.add.coefs[i]))
                return 0;
        return 1;
    case EX_MUL:
        if (a->u.mul.n != b->u.mul.n || !num_eq(a->u.mul.coef, b->u.mul.coef))
            return 0;
        for (int i = 0; i < a->u.mul.n; i++)
            if (a->u.mul.bases[i] != b->u.mul.bases[i] || !num_eq(a->u.mul.exps[i], b->u.mul.exps[i]))
                return 0;
        return 1;
    case EX_POW: return a->u.pow.base == b->u.pow.base && a->u.pow.exp == b->u.pow.exp;
    case EX_FN:
        if (a->u.fn.fn != b->u.fn.fn || a->u.fn.n != b->u.fn.n)
            return 0;
        for (int i = 0; i < a->u.fn.n; i++)
            if (a->u.fn.args[i] != b->u.fn.args[i])
                return 0;
        return 1;
    }
    unreachable();
}

static void grow(void)
{
    size_t cap = table_cap ? 2 * table_cap : 4096;
    Slot *t = arena_track(xcalloc(cap, sizeof *t));
    for (size_t i = 0; i < table_cap; i++) {
        if (!table[i].e)
            continue;
        size_t j = table[i].hash & (cap - 1);
        while (t[j].e)
            j = (j + 1) & (cap - 1);
        t[j] = table[i];
    }
    table = t;                  /* the old table stays tracked and goes with the arena */
    table_cap = cap;
}

int ex_is_interned(const Ex *e)
{
    if (!table_cap)
        return 0;
    uint64_t h = node_hash(e);
    if (h != e->hash)
        return 0;
    for (size_t j = h & (table_cap - 1); table[j].e; j = (j + 1) & (table_cap - 1))
        if (table[j].e == e)
            return 1;
    return 0;
}

/* the interned node equal to *tmp, or NULL: a lookup that creates nothing */
static Ex *find(Ex *tmp)
{
    if (!table_cap)
        return NULL;
    tmp->hash = node_hash(tmp);
    for (size_t j = tmp->hash & (table_cap - 1); table[j].e; j = (j + 1) & (table_cap - 1))
        if (table[j].hash == tmp->hash && node_eq(table[j].e, tmp))
            return table[j].e;
    return NULL;
}

Ex *ex_find_power(Ex *b, Num k)
{
    Ex tmp = {.kind = EX_MUL};
    tmp.u.mul.coef = num_int(1);
    tmp.u.mul.n = 1;
    tmp.u.mul.bases = &b;
    tmp.u.mul.exps = &k;
    return find(&tmp);
}

/* Return the interned node equal to *tmp, copying it (and its arrays) if new. */
static Ex *intern(Ex *tmp)
{
    tmp->hash = node_hash(tmp);
    if (2 * (table_n + 1) > table_cap)
        grow();
    size_t j = tmp->hash & (table_cap - 1);
    for (; table[j].e; j = (j + 1) & (table_cap - 1))
        if (table[j].hash == tmp->hash && node_eq(table[j].e, tmp))
            return table[j].e;
    if (budget_end && next_id >= budget_end && tmp->kind != EX_NUM && tmp->kind != EX_SYM) {
        if (!budget_spent)
            ex_defs_changed();      /* no memo keeps what was computed from here on */
        budget_spent = 1;
        return ex_zero;
    }
    Ex *e = arena_alloc(sizeof *e);
    *e = *tmp;
    switch (e->kind) {
    case EX_ADD: {
        int n = e->u.add.n;
        e->u.add.terms = arena_alloc((size_t)n * sizeof(Ex *));
        e->u.add.coefs = arena_alloc((size_t)n * sizeof(Num));
        memcpy(e->u.add.terms, tmp->u.add.terms, (size_t)n * sizeof(Ex *));
        memcpy(e->u.add.coefs, tmp->u.add.coefs, (size_t)n * sizeof(Num));
        break;
    }
    case EX_MUL: {
        int n = e->u.mul.n;
        e->u.mul.bases = arena_alloc((size_t)n * sizeof(Ex *));
        e->u.mul.exps = arena_alloc((size_t)n * sizeof(Num));
        memcpy(e->u.mul.bases, tmp->u.mul.bases, (size_t)n * sizeof(Ex *));
        memcpy(e->u.mul.exps, tmp->u.mul.exps, (size_t)n * sizeof(Num));
        /* trig2: which of sin(u)^k, cos(u)^k (k >= 2 an integer) are factors, for
         * the Pythagoras pass of sums; derived from the node, not part of it */
        e->u.mul.trig2 = 0;
        for (int i = 0; i < n; i++) {
            Ex *b = e->u.mul.bases[i];
            Num k = e->u.mul.exps[i];
            if (b->kind == EX_FN && num_is_int(k) && k.p >= 2)
                e->u.mul.trig2 |= b->u.fn.fn == FN_SIN ? 1u : b->u.fn.fn == FN_COS ? 2u : 0u;
        }
        break;
    }
    case EX_FN: {
        int n = e->u.fn.n;
        e->u.fn.args = arena_alloc((size_t)n * sizeof(Ex *));
        memcpy(e->u.fn.args, tmp->u.fn.args, (size_t)n * sizeof(Ex *));
        break;
    }
    case EX_NUM: case EX_SYM: case EX_POW:
        break;
    }
    e->id = next_id++;
    table[j] = (Slot){e->hash, e};
    table_n++;
#ifdef MGC_DEBUG
    if (!ex_check_node(e, stderr))
        unreachable();
#endif
    return e;
}

/* ---- leaves ---- */

Ex *ex_num(Num n)
{
    Ex tmp = {.kind = EX_NUM};
    if (n.flt && n.f == 0)
        n.f = 0.0;
    tmp.u.num = n;
    return intern(&tmp);
}

Ex *ex_int(int64_t v) { return ex_num(num_int(v)); }
Ex *ex_rat(int64_t p, int64_t q) { return ex_num(num_rat(p, q)); }

Ex *ex_float(double f, const char *text)
{
    Num n = num_flt(f);
    n.text = text ? arena_strdup(text) : NULL;
    return ex_num(n);
}

static int next_sym_id = 1;

Sym *sym_new(const char *name, SymKind kind, int order, Sym *base)
{
    Sym *s = arena_alloc(sizeof *s);
    s->name = arena_strdup(name);
    s->kind = kind;
    s->order = order;
    s->base = base ? base : s;
    s->id = next_sym_id++;
    Ex tmp = {.kind = EX_SYM};
    tmp.u.sym = s;
    s->node = intern(&tmp);
    return s;
}

Ex *ex_sym(Sym *s) { return s->node; }

static Sym *the_t, *the_pi;
Sym *sym_t(void) { return the_t; }
Sym *sym_pi(void) { return the_pi; }

void ex_init(void)
{
    if (ex_zero)
        return;
    ex_zero = ex_int(0);
    ex_one = ex_int(1);
    the_t = sym_new("t", SYM_T, 0, NULL);
    the_pi = sym_new("pi", SYM_PI, 0, NULL);
}

static int divzero;
int ex_divided_by_zero(void) { int d = divzero; divzero = 0; return d; }

int ex_is_num(const Ex *e) { return e->kind == EX_NUM; }
int ex_operands(Ex *e, Ex *pair[2], Ex *const **ops)
{
    switch (e->kind) {
    case EX_ADD: *ops = e->u.add.terms; return e->u.add.n;
    case EX_MUL: *ops = e->u.mul.bases; return e->u.mul.n;
    case EX_FN: *ops = e->u.fn.args; return e->u.fn.n;
    case EX_POW:
        pair[0] = e->u.pow.base;
        pair[1] = e->u.pow.exp;
        *ops = pair;
        return 2;
    case EX_NUM:
    case EX_SYM:
        break;
    }
    *ops = NULL;
    return 0;
}

Ex *ex_rebuild(Ex *e, Ex **ops)
{
    switch (e->kind) {
    case EX_ADD: return ex_add(ex_lincomb(e->u.add.n, ops, e->u.add.coefs), ex_num(e->u.add.coef));
    case EX_MUL: return ex_monomial(e->u.mul.coef, e->u.mul.n, ops, e->u.mul.exps);
    case EX_POW: return ex_pow(ops[0], ops[1]);
    case EX_FN: return ex_fn(e->u.fn.fn, e->u.fn.n, ops);
    case EX_NUM:
    case EX_SYM:
        break;
    }
    return e;
}

Ex *ex_map_operands(Ex *e, Ex *(*f)(void *ctx, Ex *op), void *ctx)
{
    Ex *pair[2];
    Ex *const *ops;
    int n = ex_operands(e, pair, &ops);
    if (n == 0)
        return e;
    Ex **v = xmalloc((size_t)n * sizeof *v);
    int same = 1;
    for (int i = 0; i < n; i++) {
        v[i] = f(ctx, ops[i]);
        same &= v[i] == ops[i];
    }
    /* nodes are canonical: the same operands rebuild e itself, so it is not rebuilt */
    Ex *r = same ? e : ex_rebuild(e, v);
    free(v);
    return r;
}

int ex_is_zero(const Ex *e) { return e->kind == EX_NUM && num_is_zero(e->u.num); }
int ex_is_one(const Ex *e) { return e->kind == EX_NUM && num_is_one(e->u.num); }

int ex_is_int(const Ex *e, int64_t *v)
{
    if (e->kind != EX_NUM || !num_is_int(e->u.num))
        return 0;
    if (v)
        *v = e->u.num.p;
    return 1;
}

/* the exact 1 (a float 1.0 is a number as written, not the unit) */
static int exact_one(Num a) { return !a.flt && a.p == 1 && a.q == 1; }

/* an integral float exponent is the exact integer: x^2.0 is x^2 */
static Num norm_exp(Num k)
{
    if (k.flt && isfinite(k.f) && k.f == floor(k.f) && fabs(k.f) < 9007199254740992.0)
        return num_int((int64_t)k.f);
    return k;
}

/* ---- accumulators of (term, coefficient) or (base, exponent) pairs ---- */

typedef struct Pair { Ex *e; Num c; } Pair;
typedef struct Acc { Num coef; int n, cap; Pair *v; } Acc;

static void acc_push(Acc *a, Ex *e, Num c)
{
    if (a->n == a->cap) {
        a->cap = a->cap ? 2 * a->cap : 8;
        a->v = xrealloc(a->v, (size_t)a->cap * sizeof *a->v);
    }
    a->v[a->n++] = (Pair){e, c};
}

static int by_id(const void *x, const void *y)
{
    const Pair *a = x, *b = y;
    return (a->e->id > b->e->id) - (a->e->id < b->e->id);
}

/* sort by id, merge equal nodes by adding their numbers, drop zeros */
static void acc_merge(Acc *a)
{
    int sorted = 1;
    for (int i = 1; i < a->n && sorted; i++)
        sorted = a->v[i - 1].e->id < a->v[i].e->id;
    if (!sorted)
        qsort(a->v, (size_t)a->n, sizeof *a->v, by_id);
    int k = 0;
    for (int i = 0; i < a->n; i++) {
        if (k > 0 && a->v[k - 1].e == a->v[i].e)
            a->v[k - 1].c = num_add(a->v[k - 1].c, a->v[i].c);
        else
            a->v[k++] = a->v[i];
    }
    int m = 0;
    for (int i = 0; i < k; i++)
        if (!num_is_zero(a->v[i].c))
            a->v[m++] = a->v[i];
    a->n = m;
}

/* {==== sums ==== */

/* the product without its numeric coefficient */
static Ex *mul_rest(Ex *m)
{
    if (m->u.mul.n == 1 && exact_one(m->u.mul.exps[0]))
        return m->u.mul.bases[0];
    Ex tmp = {.kind = EX_MUL};
    tmp.u.mul.coef = num_int(1);
    tmp.u.mul.n = m->u.mul.n;
    tmp.u.mul.bases = m->u.mul.bases;
    tmp.u.mul.exps = m->u.mul.exps;
    return intern(&tmp);
}

static void add_term(Acc *a, Ex *e, Num c)
{
    switch (e->kind) {
    case EX_NUM:
        a->coef = num_add(a->coef, num_mul(c, e->u.num));
        return;
    case EX_ADD:
        a->coef = num_add(a->coef, num_mul(c, e->u.add.coef));
        for (int i = 0; i < e->u.add.n; i++)
            acc_push(a, e->u.add.terms[i], num_mul(c, e->u.add.coefs[i]));
        return;
    case EX_MUL:
        if (!exact_one(e->u.mul.coef)) {
            acc_push(a, mul_rest(e), num_mul(c, e->u.mul.coef));
            return;
        }
        break;
    case EX_SYM: case EX_POW: case EX_FN:
        break;
    }
    acc_push(a, e, c);
}

static Ex *scale(Ex *e, Num c);

/* The exponent of base b in the product term t (a product with coefficient 1,
 * or a lone factor), or 0 if b is not a factor. */
static Num exp_of(Ex *t, Ex *b)
{
    if (t == b)
        return num_int(1);
    if (t->kind == EX_MUL)
        for (int i = 0; i < t->u.mul.n; i++)
            if (t->u.mul.bases[i] == b)
                return t->u.mul.exps[i];
    return num_int(0);
}

static int nfactors(Ex *t) { return t->kind == EX_MUL ? t->u.mul.n : 1; }
static Ex *factor_at(Ex *t, int i) { return t->kind == EX_MUL ? t->u.mul.bases[i] : t; }
static Num exp_at(Ex *t, int i) { return t->kind == EX_MUL ? t->u.mul.exps[i] : num_int(1); }

/* Is tj = ti * cos(a)^2 / sin(a)^2 exactly?  (Both are terms of one sum, so
 * they have the coefficient 1; s and c are the nodes sin(a) and cos(a).) */
static int pyth_partner(Ex *ti, Ex *tj, Ex *s, Ex *c)
{
    Num si = exp_of(ti, s), ci = exp_of(ti, c), sj = exp_of(tj, s), cj = exp_of(tj, c);
    if (!num_eq(sj, num_add(si, num_int(-2))) || !num_eq(cj, num_add(ci, num_int(2))))
        return 0;
    /* every other factor the same, with the same exponent (both lists sorted by id) */
    int i = 0, j = 0, ni = nfactors(ti), nj = nfactors(tj);
    for (;;) {
        while (i < ni && (factor_at(ti, i) == s || factor_at(ti, i) == c))
            i++;
        while (j < nj && (factor_at(tj, j) == s || factor_at(tj, j) == c))
            j++;
        if (i == ni || j == nj)
            return i == ni && j == nj;
        if (factor_at(ti, i) != factor_at(tj, j) || !num_eq(exp_at(ti, i), exp_at(tj, j)))
            return 0;
        i++;
        j++;
    }
}

/* k*R*sin(a)^2 + k*R*cos(a)^2 -> k*R, wherever the pair appears in the sum
 * (R may contain further powers of sin(a) and cos(a)).  Cheap when there is
 * nothing to do: no node is built until a pair is found. */
static int has_square(Ex *t, FnId fn)
{
    return t->kind == EX_MUL && (t->u.mul.trig2 & (fn == FN_SIN ? 1u : 2u));
}

/* The signature of term t of coefficient c with respect to the argument x: a hash of c and of
 * t's factors other than sin(x) and cos(x), with the exponents ks and kc of those two added
 * in.  A term's partner (t * cos(x)^2 / sin(x)^2, same coefficient) has the signature of t with
 * ks - 2 and kc + 2. */
static uint64_t pyth_sig(Ex *t, Num c, Ex *x, Num ks, Num kc)
{
    uint64_t h = mix(mix(mix(x->id, num_hash(c)), num_hash(ks)), num_hash(kc) ^ 0x5bd1e995u);
    for (int i = 0; i < nfactors(t); i++) {
        Ex *f = factor_at(t, i);
        if (f->kind == EX_FN && (f->u.fn.fn == FN_SIN || f->u.fn.fn == FN_COS) && f->u.fn.args[0] == x)
            continue;
        h = mix(mix(h, (uint64_t)f->id), num_hash(exp_at(t, i)));
    }
    return h;
}

/* the exponents of sin(x) and cos(x) in t, and t's factor cos(x) (NULL if none) */
static void trig_exps(Ex *t, Ex *x, Num *ks, Num *kc, Ex **cos)
{
    *ks = *kc = num_int(0);
    *cos = NULL;
    for (int i = 0; i < nfactors(t); i++) {
        Ex *f = factor_at(t, i);
        if (f->kind != EX_FN || f->u.fn.args[0] != x)
            continue;
        if (f->u.fn.fn == FN_SIN)
            *ks = exp_at(t, i);
        else if (f->u.fn.fn == FN_COS) {
            *kc = exp_at(t, i);
            *cos = f;
        }
    }
}

typedef struct PythSlot { uint64_t sig; int term; } PythSlot;

/* Collapses the first pair, in the order of the terms and of their factors, that a search of
 * every term j for each factor sin(x)^k (k >= 2) of each term i finds; but finds each term's
 * partner by its signature in a hash table of every term's signatures, one for each x of a
 * factor sin(x) or cos(x) it has: a sum of n terms full of squares of sines and cosines
 * (Kane's equations of frames turned by two coordinates) took n^2 steps a pair, and minutes.
 * Terms are distinct after acc_merge, so a signature names at most one term (a hash
 * collision is ruled out by pyth_partner). */
/* A sum of PYTH_BATCH terms or more collapses every pair one pass finds, each term in one
 * pair at most, the pairs in the same order; then the sum is merged and searched again.  One
 * pair a pass, a sum of 15,000 terms with some 120 pairs (Lagrange's equations of three bodies
 * solved by Cramer's rule, issue 26) took seconds, and its Solve minutes.  Smaller sums keep
 * one pair a pass: a pair's collapsed term may merge with another term and change the next
 * pair found, and their results stay as they were. */
enum { PYTH_BATCH = 1000 };

static int collapse_pythagoras(Acc *a)
{
    int nsin = 0, ncos = 0;
    for (int i = 0; i < a->n && !(nsin && ncos); i++) {
        nsin += has_square(a->v[i].e, FN_SIN);
        ncos += has_square(a->v[i].e, FN_COS);
    }
    if (!nsin || !ncos)
        return 0;
    /* the table: open addressing, at least twice as many slots as signatures */
    int nsig = 0;
    for (int j = 0; j < a->n; j++)
        for (int g = 0; g < nfactors(a->v[j].e); g++) {
            Ex *f = factor_at(a->v[j].e, g);
            nsig += f->kind == EX_FN && (f->u.fn.fn == FN_SIN || f->u.fn.fn == FN_COS);
        }
    size_t cap = 16;
    while (cap < 2 * (size_t)nsig + 2)
        cap *= 2;
    PythSlot *tab = xmalloc(cap * sizeof *tab);
    for (size_t k = 0; k < cap; k++)
        tab[k].term = -1;
    for (int j = 0; j < a->n; j++) {
        Ex *tj = a->v[j].e;
        for (int g = 0; g < nfactors(tj); g++) {
            Ex *f = factor_at(tj, g);
            if (f->kind != EX_FN || (f->u.fn.fn != FN_SIN && f->u.fn.fn != FN_COS))
                continue;
            Ex *x = f->u.fn.args[0], *c;
            Num ks, kc;
            if (f->u.fn.fn == FN_COS) {
                trig_exps(tj, x, &ks, &kc, &c);
                if (!num_is_zero(ks))
                    continue;           /* entered once, with its sin factor */
            } else
                trig_exps(tj, x, &ks, &kc, &c);
            uint64_t sig = pyth_sig(tj, a->v[j].c, x, ks, kc);
            size_t k = sig & (cap - 1);
            while (tab[k].term >= 0)
                k = (k + 1) & (cap - 1);
            tab[k] = (PythSlot){sig, j};
        }
    }
    int found = 0, batch = a->n >= PYTH_BATCH, n0 = a->n;
    char *used = batch ? xcalloc((size_t)n0, 1) : NULL;
    for (int i = 0; i < n0 && (batch || !found); i++) {
        Ex *ti = a->v[i].e;
        if (batch && used[i])
            continue;
        for (int f = 0; f < nfactors(ti) && (batch || !found); f++) {
            Ex *s = factor_at(ti, f);
            Num k = exp_at(ti, f);
            if (s->kind != EX_FN || s->u.fn.fn != FN_SIN || !num_is_int(k) || k.p < 2)
                continue;
            Ex *x = s->u.fn.args[0], *ci;
            Num ks, kc;
            trig_exps(ti, x, &ks, &kc, &ci);
            uint64_t want = pyth_sig(ti, a->v[i].c, x, num_add(ks, num_int(-2)), num_add(kc, num_int(2)));
            /* the smallest matching term j: the one the search in order would find first */
            int best = -1;
            Ex *bestcos = NULL;
            for (size_t q = want & (cap - 1); tab[q].term >= 0; q = (q + 1) & (cap - 1)) {
                int j = tab[q].term;
                if (tab[q].sig != want || j == i || (best >= 0 && j > best) || (batch && used[j]) ||
                    !num_eq(a->v[j].c, a->v[i].c))
                    continue;
                Ex *tj = a->v[j].e, *cj;
                Num sj, cjk;
                trig_exps(tj, x, &sj, &cjk, &cj);
                if (cj && pyth_partner(ti, tj, s, cj)) {
                    best = j;
                    bestcos = cj;
                }
            }
            if (best < 0)
                continue;
            (void)bestcos;
            int j = best;
            Num coef = a->v[i].c;
            Ex *rest = ex_div(ti, ex_powi(s, 2));
            found = 1;
            if (batch) {
                used[i] = used[j] = 1;
                add_term(a, rest, coef);        /* after the n0 terms searched */
                break;                          /* ti is taken: the next term */
            }
            int hi2 = i > j ? i : j, lo2 = i > j ? j : i;
            a->v[hi2] = a->v[--a->n];
            a->v[lo2] = a->v[--a->n];
            add_term(a, rest, coef);
        }
    }
    if (batch && found) {
        int k = 0;
        for (int i = 0; i < a->n; i++)
            if (i >= n0 || !used[i])
                a->v[k++] = a->v[i];
        a->n = k;
    }
    free(used);
    free(tab);
    return found;
}

/* TMP (an Add or a Mul with its coefficient and count set) with A's pairs as its terms and
 * coefficients (E and C point into TMP), interned: intern copies what it keeps */
static Ex *intern_pairs(Ex *tmp, const Acc *a, Ex ***e, Num **c)
{
    *e = xmalloc((size_t)a->n * sizeof(Ex *));
    *c = xmalloc((size_t)a->n * sizeof(Num));
    for (int i = 0; i < a->n; i++) {
        (*e)[i] = a->v[i].e;
        (*c)[i] = a->v[i].c;
    }
    Ex *r = intern(tmp);
    free(*e);
    free(*c);
    return r;
}

static Ex *acc_build(Acc *a)
{
    acc_merge(a);
    while (collapse_pythagoras(a))
        acc_merge(a);
    Ex *r;
    if (a->n > 0 && num_is_zero(a->coef))
        a->coef = num_int(0);                   /* x + 0.0 is x */
    if (a->n == 0)
        r = ex_num(a->coef);
    else if (a->n == 1 && num_is_zero(a->coef))
        r = scale(a->v[0].e, a->v[0].c);
    else {
        Ex tmp = {.kind = EX_ADD};
        tmp.u.add.coef = a->coef;
        tmp.u.add.n = a->n;
        r = intern_pairs(&tmp, a, &tmp.u.add.terms, &tmp.u.add.coefs);
    }
    free(a->v);
    return r;
}

Ex *ex_addv(int n, Ex **terms)
{
    Acc a = {num_int(0), 0, 0, NULL};
    for (int i = 0; i < n; i++)
        add_term(&a, terms[i], num_int(1));
    return acc_build(&a);
}

Ex *ex_add(Ex *x, Ex *y)
{
    if (ex_is_zero(x) && !x->u.num.flt)
        return y;
    if (ex_is_zero(y) && !y->u.num.flt)
        return x;
    Ex *v[2] = {x, y};
    return ex_addv(2, v);
}

Ex *ex_sub(Ex *x, Ex *y) { return ex_add(x, ex_neg(y)); }

Ex *ex_lincomb(int n, Ex **terms, const Num *coefs)
{
    Acc a = {num_int(0), 0, 0, NULL};
    for (int i = 0; i < n; i++)
        add_term(&a, terms[i], coefs[i]);
    return acc_build(&a);
}

/* }==== */

/* {==== products ==== */

static int mul_factor(Acc *a, Ex *e, Num k);

/* (b^k)^p combines to b^(k*p) when p is an integer or -1 < k <= 1: true on the
 * principal branch whatever the sign of b, so (x^2)^(1/2) stays as it is */
static int combines(Num k, Num p)
{
    if (num_is_int(p))
        return 1;
    double v = num_val(k);
    return v > -1 && v <= 1;
}

/* b^k for a number b (the node e): folded into the coefficient when exact,
 * otherwise normalized (see the file comment).  Returns 1 unless it pushed
 * (e, k) unchanged. */
static int num_factor(Acc *a, Ex *e, Num k)
{
    Num b = e->u.num, r;
    if (num_is_zero(b) && num_sign(k) < 0) {
        divzero = 1;
        a->coef = num_mul(a->coef, num_flt(INFINITY));
        return 1;
    }
    if (num_pow(b, k, &r)) {
        a->coef = num_mul(a->coef, r);
        return 1;
    }
    if (b.flt || k.flt) {
        acc_push(a, e, k);                      /* (-2.0)^0.5: kept as written */
        return 0;
    }
    /* exact b, exact k = P/Q with Q > 1 */
    if (b.p > 0 && b.q != 1) {                  /* (p/q)^k = p^k * q^-k */
        if (b.p != 1)
            num_factor(a, ex_int(b.p), k);
        num_factor(a, ex_int(b.q), num_neg(k));
        return 1;
    }
    if (b.p > 1 && b.q == 1) {                  /* a perfect power: 4^(1/3) = 2^(2/3) */
        int64_t m;
        for (int j = 62; j >= 2; j--) {
            Num r;
            if ((int64_t)1 << j > b.p)
                continue;                       /* b < 2^j: not a j-th power */
            if (num_pow(b, num_rat(1, j), &r) && !r.flt && r.q == 1 && (m = r.p) > 1) {
                num_factor(a, ex_int(m), num_mul(k, num_int(j)));
                return 1;
            }
        }
    }
    Num n = num_round(k, 'f');
    if (!num_is_zero(n)) {                      /* b^(n+f) = b^n * b^f, 0 < f < 1 */
        Num bn;
        if (num_pow(b, n, &bn))
            a->coef = num_mul(a->coef, bn);
        acc_push(a, e, num_add(k, num_neg(n)));
        return 1;
    }
    acc_push(a, e, k);
    return 0;
}

/* m^k for a product m */
static int mul_pow_factor(Acc *a, Ex *m, Num k)
{
    if (num_is_int(k)) {                        /* (c*prod b^e)^k = c^k * prod b^(e*k) */
        Num rc;
        if (!num_pow(m->u.mul.coef, k, &rc))
            rc = num_flt(pow(num_val(m->u.mul.coef), num_val(k)));
        a->coef = num_mul(a->coef, rc);
        for (int i = 0; i < m->u.mul.n; i++)
            acc_push(a, m->u.mul.bases[i], num_mul(m->u.mul.exps[i], k));
        return 1;
    }
    int changed = 0;
    Ex *rest = m;
    Num c = m->u.mul.coef;
    if (!exact_one(c) && num_sign(c) > 0) {    /* (c*X)^k = c^k * X^k for c > 0 */
        num_factor(a, ex_num(c), k);
        rest = mul_rest(m);
        changed = 1;
        if (rest->kind != EX_MUL) {
            mul_factor(a, rest, k);
            return 1;
        }
    }
    if (exact_one(rest->u.mul.coef) && rest->u.mul.n == 1 && combines(rest->u.mul.exps[0], k)) {
        acc_push(a, rest->u.mul.bases[0], num_mul(rest->u.mul.exps[0], k));
        return 1;
    }
    acc_push(a, rest, k);
    return changed;
}

/* The content of a sum with exact coefficients: g > 0 with every coefficient a
 * multiple of it and gcd 1 left (x/2 + 3/2: 1/2), negated when the first
 * coefficient is negative and `sign` is asked for; 1 when there is a float. */
static Num content(Ex *s, int sign)
{
    Num g = s->u.add.coefs[0];
    if (g.flt || s->u.add.coef.flt)
        return num_int(1);
    g = num_sign(g) < 0 ? num_neg(g) : g;
    for (int i = 1; i < s->u.add.n; i++) {
        Num c = s->u.add.coefs[i];
        if (c.flt)
            return num_int(1);
        g = num_gcd(g, num_sign(c) < 0 ? num_neg(c) : c);
    }
    if (!num_is_zero(s->u.add.coef)) {
        Num c = s->u.add.coef;
        g = num_gcd(g, num_sign(c) < 0 ? num_neg(c) : c);
    }
    /* the primitive coefficients are integers that may not fit where the rationals did */
    for (int i = 0; i < s->u.add.n; i++)
        if (!num_quotient_fits(s->u.add.coefs[i], g))
            return num_int(1);
    if (!num_quotient_fits(s->u.add.coef, g))
        return num_int(1);
    return sign && num_sign(s->u.add.coefs[0]) < 0 ? num_neg(g) : g;
}

/* s^k for a sum s: a sum that is a factor is primitive (content 1, and a
 * positive first coefficient under an integer power), the content going to the
 * coefficient, so that (x + 3/2)*(2*x + 3)^-1 is 1/2 and e/e is 1 */
static int add_factor(Acc *a, Ex *s, Num k)
{
    Num g = content(s, num_is_int(k));
    if (exact_one(g)) {
        acc_push(a, s, k);
        return 0;
    }
    Ex *p = scale(s, num_inv(g));
    num_factor(a, ex_num(g), k);
    acc_push(a, p, k);
    return 1;
}

/* push e^k, normalized; 1 unless (e, k) went in unchanged */
static int mul_factor(Acc *a, Ex *e, Num k)
{
    switch (e->kind) {
    case EX_NUM: return num_factor(a, e, k);
    case EX_MUL: return mul_pow_factor(a, e, k);
    case EX_ADD: return add_factor(a, e, k);
    case EX_SYM: case EX_POW: case EX_FN:
        break;
    }
    acc_push(a, e, k);
    return 0;
}

static Ex *mul_build(Acc *a)
{
    for (;;) {
        acc_merge(a);
        int need = 0;
        for (int i = 0; i < a->n; i++) {
            a->v[i].c = norm_exp(a->v[i].c);
            need |= a->v[i].e->kind == EX_NUM || a->v[i].e->kind == EX_MUL;
        }
        if (!need)
            break;
        if (a->coef.flt) {
            /* a float coefficient takes the numeric factors in: 0.25*2^(1/2) is 0.3535534 */
            int m = 0;
            for (int i = 0; i < a->n; i++) {
                Ex *e = a->v[i].e;
                double v = e->kind == EX_NUM ? pow(num_val(e->u.num), num_val(a->v[i].c)) : NAN;
                if (isfinite(v))
                    a->coef = num_mul(a->coef, num_flt(v));
                else
                    a->v[m++] = a->v[i];
            }
            a->n = m;
        }
        /* merged exponents may let numeric and product bases simplify:
         * 2^(1/2)*2^(1/2) = 2, (x*y)^(1/2)*(x*y)^(1/2)*z = x*y*z */
        Acc b = {a->coef, 0, 0, NULL};
        int changed = 0;
        for (int i = 0; i < a->n; i++) {
            Ex *e = a->v[i].e;
            if (e->kind == EX_NUM || e->kind == EX_MUL)
                changed |= mul_factor(&b, e, a->v[i].c);
            else
                acc_push(&b, e, a->v[i].c);
        }
        free(a->v);
        *a = b;
        if (!changed)
            break;
    }
    Ex *r;
    if (num_is_zero(a->coef))
        r = a->coef.flt ? ex_num(num_flt(0.0)) : ex_zero;      /* 0*x = 0 */
    else if (a->n == 0)
        r = ex_num(a->coef);
    else if (a->n == 1 && exact_one(a->v[0].c) && exact_one(a->coef))
        r = a->v[0].e;
    else if (a->n == 1 && exact_one(a->v[0].c) && a->v[0].e->kind == EX_ADD) {
        r = scale(a->v[0].e, a->coef);      /* numbers distribute over a sum */
    } else {
        Ex tmp = {.kind = EX_MUL};
        tmp.u.mul.coef = a->coef;
        tmp.u.mul.n = a->n;
        r = intern_pairs(&tmp, a, &tmp.u.mul.bases, &tmp.u.mul.exps);
    }
    free(a->v);
    return r;
}

/* c*e, canonical */
static Ex *scale(Ex *e, Num c)
{
    if (exact_one(c))
        return e;
    if (e->kind == EX_ADD) {
        Acc a = {num_int(0), 0, 0, NULL};
        add_term(&a, e, c);
        return acc_build(&a);
    }
    Acc a = {c, 0, 0, NULL};
    mul_factor(&a, e, num_int(1));
    return mul_build(&a);
}

Ex *ex_mul(Ex *x, Ex *y)
{
    if (ex_is_one(x) && !x->u.num.flt)
        return y;
    if (ex_is_one(y) && !y->u.num.flt)
        return x;
    if (x->kind == EX_NUM)
        return scale(y, x->u.num);
    if (y->kind == EX_NUM)
        return scale(x, y->u.num);
    Acc a = {num_int(1), 0, 0, NULL};
    mul_factor(&a, x, num_int(1));
    mul_factor(&a, y, num_int(1));
    return mul_build(&a);
}

Ex *ex_mulv(int n, Ex **factors)
{
    Acc a = {num_int(1), 0, 0, NULL};
    for (int i = 0; i < n; i++)
        mul_factor(&a, factors[i], num_int(1));
    return mul_build(&a);
}

Ex *ex_monomial(Num coef, int n, Ex **bases, const Num *exps)
{
    Acc a = {coef, 0, 0, NULL};
    for (int i = 0; i < n; i++) {
        Num k = norm_exp(exps[i]);
        if (num_is_zero(k))
            continue;
        if (ex_is_zero(bases[i]) && num_sign(k) < 0) {
            divzero = 1;
            free(a.v);
            return ex_float(INFINITY, NULL);
        }
        mul_factor(&a, bases[i], k);
    }
    return mul_build(&a);
}

Ex *ex_neg(Ex *x) { return scale(x, num_int(-1)); }

Ex *ex_powi(Ex *x, int64_t k) { return ex_pow(x, ex_int(k)); }

Ex *ex_pow(Ex *x, Ex *y)
{
    if (y->kind == EX_NUM) {
        Num k = norm_exp(y->u.num);
        if (num_is_zero(k))
            return ex_one;                  /* x^0 = 1, 0^0 = 1 as in C's pow */
        if (exact_one(k))
            return x;
        if (x->kind == EX_NUM && num_is_zero(x->u.num) && num_sign(k) < 0) {
            divzero = 1;
            return ex_float(INFINITY, NULL);
        }
        if (x->kind == EX_NUM && num_is_zero(x->u.num))
            return x;                       /* 0^k = 0 for k > 0: sqrt(0) is 0 */
        Acc a = {num_int(1), 0, 0, NULL};
        mul_factor(&a, x, k);
        return mul_build(&a);
    }
    if (ex_is_one(x) && !x->u.num.flt)
        return x;
    Ex tmp = {.kind = EX_POW};
    tmp.u.pow.base = x;
    tmp.u.pow.exp = y;
    return intern(&tmp);
}

Ex *ex_div(Ex *x, Ex *y)
{
    if (y->kind == EX_NUM && num_is_zero(y->u.num)) {
        divzero = 1;
        return ex_float(NAN, NULL);
    }
    return ex_mul(x, ex_powi(y, -1));
}

/* }==== */

/* {==== functions ==== */

static const char *const fn_names[] = {
#define MATH(id, name, arity, args, cname, mname, pyname) name,
#include "command_list.h"
};
static const char *const fn_lnames[][LANG_COUNT] = {
#define MATH(id, name, arity, args, cname, mname, pyname) {cname, mname, pyname},
#include "command_list.h"
};
static const int fn_arities[] = {
#define MATH(id, name, arity, args, cname, mname, pyname) arity,
#include "command_list.h"
};

const char *fn_name(FnId fn) { return fn_names[fn]; }
const char *fn_cname(FnId fn) { return fn_lnames[fn][LANG_C]; }
const char *fn_lang_name(FnId fn, LangId lang) { return fn_lnames[fn][lang]; }
int fn_arity(FnId fn) { return fn_arities[fn]; }

int fn_lookup(const char *name)
{
    for (int i = 0; i < FN_COUNT; i++)
        if (name_eq(name, fn_names[i]))
            return i;
    return -1;
}

double fn_apply(FnId fn, int n, const double *x)
{
    switch (fn) {
    case FN_SIN: return sin(x[0]);
    case FN_COS: return cos(x[0]);
    case FN_TAN: return tan(x[0]);
    case FN_ASIN: return asin(x[0]);
    case FN_ACOS: return acos(x[0]);
    case FN_ATAN: return atan(x[0]);
    case FN_ATAN2: return atan2(x[0], x[1]);
    case FN_SINH: return sinh(x[0]);
    case FN_COSH: return cosh(x[0]);
    case FN_TANH: return tanh(x[0]);
    case FN_EXP: return exp(x[0]);
    case FN_LOG: return log(x[0]);
    case FN_LOG10: return log10(x[0]);
    case FN_ABS: return fabs(x[0]);
    case FN_SIGN: return x[0] > 0 ? 1 : x[0] < 0 ? -1 : 0;
    case FN_MIN: { double v = x[0]; for (int i = 1; i < n; i++) v = fmin(v, x[i]); return v; }
    case FN_MAX: { double v = x[0]; for (int i = 1; i < n; i++) v = fmax(v, x[i]); return v; }
    case FN_FLOOR: return floor(x[0]);
    case FN_CEIL: return ceil(x[0]);
    case FN_ROUND: return round(x[0]);
    case FN_INT: return trunc(x[0]);
    case FN_COUNT: break;
    }
    unreachable();
}

/* a leading minus sign: -x, -2*x, -(x+y) with a negative first coefficient */
static int negative(Ex *e)
{
    switch (e->kind) {
    case EX_NUM: return num_sign(e->u.num) < 0;
    case EX_MUL: return num_sign(e->u.mul.coef) < 0;
    case EX_ADD: return e->u.add.n > 0 && num_is_zero(e->u.add.coef) && num_sign(e->u.add.coefs[0]) < 0;
    case EX_SYM: case EX_POW: case EX_FN: return 0;
    }
    unreachable();
}

/* If e is r*pi with r an exact rational (pi itself: r = 1), set *r. */
static int pi_multiple(Ex *e, Num *r)
{
    if (e->kind == EX_SYM && e->u.sym->kind == SYM_PI) {
        *r = num_int(1);
        return 1;
    }
    if (e->kind == EX_MUL && e->u.mul.n == 1 && !e->u.mul.coef.flt && exact_one(e->u.mul.exps[0])
        && e->u.mul.bases[0]->kind == EX_SYM && e->u.mul.bases[0]->u.sym->kind == SYM_PI) {
        *r = e->u.mul.coef;
        return 1;
    }
    return 0;
}

/* sin, cos or tan at r*pi, exactly, when r is a multiple of 1/6 or 1/4; else NULL */
static Ex *trig_at_pi(FnId fn, Num r)
{
    if (r.flt || 24 % r.q != 0)
        return NULL;
    int64_t k = (r.p % (2 * r.q)) * (24 / r.q);      /* the angle is k*pi/24, 0 <= k < 48 */
    if (k < 0)
        k += 48;
    if (fn == FN_TAN) {
        Ex *s = trig_at_pi(FN_SIN, num_rat(k, 24)), *c = trig_at_pi(FN_COS, num_rat(k, 24));
        return s && c && !ex_is_zero(c) ? ex_div(s, c) : NULL;
    }
    if (fn == FN_COS)
        k = (k + 12) % 48;                  /* cos(x) = sin(x + pi/2) */
    int neg = k >= 24;                      /* sin(x + pi) = -sin(x) */
    if (neg)
        k -= 24;
    if (k > 12)
        k = 24 - k;                         /* sin(pi - x) = sin(x) */
    Ex *v;
    switch (k) {
    case 0: v = ex_zero; break;
    case 4: v = ex_rat(1, 2); break;                                            /* pi/6 */
    case 6: v = ex_div(ex_pow(ex_int(2), ex_rat(1, 2)), ex_int(2)); break;      /* pi/4 */
    case 8: v = ex_div(ex_pow(ex_int(3), ex_rat(1, 2)), ex_int(2)); break;      /* pi/3 */
    case 12: v = ex_one; break;
    default: return NULL;
    }
    return neg ? ex_neg(v) : v;
}

static int by_node_id(const void *x, const void *y)
{
    const Ex *a = *(Ex *const *)x, *b = *(Ex *const *)y;
    return (a->id > b->id) - (a->id < b->id);
}

static Ex *fn_numeric(FnId fn, int n, Ex **args)
{
    int anyflt = 0;
    for (int i = 0; i < n; i++) {
        if (args[i]->kind != EX_NUM)
            return NULL;
        anyflt |= args[i]->u.num.flt;
    }
    double *x = xmalloc((size_t)n * sizeof *x);
    for (int i = 0; i < n; i++)
        x[i] = num_val(args[i]->u.num);
    double v = fn_apply(fn, n, x);
    int finite_in = 1;
    for (int i = 0; i < n; i++)
        finite_in &= isfinite(x[i]) != 0;
    double x0 = x[0];
    free(x);
    if (anyflt)                             /* a float argument: a float, unless it is not a number */
        return isfinite(v) || !finite_in ? ex_float(v, NULL) : NULL;
    Num a = args[0]->u.num;
    switch (fn) {
    case FN_ABS: return num_sign(a) < 0 ? ex_neg(args[0]) : args[0];
    case FN_SIGN: return ex_int(num_sign(a));
    case FN_FLOOR: return ex_num(num_round(a, 'f'));
    case FN_CEIL: return ex_num(num_round(a, 'c'));
    case FN_ROUND: return ex_num(num_round(a, 'r'));
    case FN_INT: return ex_num(num_round(a, 't'));
    case FN_MIN: case FN_MAX: {
        Ex *best = args[0];
        for (int i = 1; i < n; i++) {
            int c = num_cmp(args[i]->u.num, best->u.num);
            if (fn == FN_MIN ? c < 0 : c > 0)
                best = args[i];
        }
        return best;
    }
    case FN_SIN: case FN_TAN: case FN_ASIN: case FN_ATAN: case FN_SINH: case FN_TANH:
        return x0 == 0 ? ex_zero : NULL;
    case FN_COS: case FN_COSH: case FN_EXP:
        return x0 == 0 ? ex_one : NULL;
    case FN_LOG: case FN_LOG10:
        return x0 == 1 ? ex_zero : NULL;
    case FN_ACOS:
        return x0 == 1 ? ex_zero : NULL;
    case FN_ATAN2:
        return num_is_zero(a) && num_sign(args[1]->u.num) > 0 ? ex_zero : NULL;
    case FN_COUNT:
        break;
    }
    unreachable();
}

Ex *ex_fn(FnId fn, int n, Ex **args)
{
    Ex *r = fn_numeric(fn, n, args);
    if (r)
        return r;
    Num k;
    if ((fn == FN_SIN || fn == FN_COS || fn == FN_TAN) && n == 1 && pi_multiple(args[0], &k)
        && (r = trig_at_pi(fn, k)))
        return r;
    if (n == 1 && negative(args[0])) {
        Ex *m = ex_neg(args[0]);
        switch (fn) {
        case FN_SIN: case FN_TAN: case FN_ASIN: case FN_ATAN: case FN_SINH: case FN_TANH:
        case FN_SIGN: case FN_ROUND: case FN_INT:
            return ex_neg(ex_fn1(fn, m));
        case FN_COS: case FN_COSH: case FN_ABS:
            return ex_fn1(fn, m);
        case FN_ACOS: case FN_ATAN2: case FN_EXP: case FN_LOG: case FN_LOG10:
        case FN_MIN: case FN_MAX: case FN_FLOOR: case FN_CEIL: case FN_COUNT:
            break;
        }
    }
    Ex **v = args;
    if ((fn == FN_MIN || fn == FN_MAX) && n > 1) {
        /* commutative and idempotent: sorted by id, duplicates dropped */
        v = xmalloc((size_t)n * sizeof *v);
        memcpy(v, args, (size_t)n * sizeof *v);
        qsort(v, (size_t)n, sizeof *v, by_node_id);
        int m = 1;
        for (int i = 1; i < n; i++)
            if (v[i] != v[m - 1])
                v[m++] = v[i];
        if (m == 1) {
            r = v[0];
            free(v);
            return r;
        }
        n = m;
    }
    Ex tmp = {.kind = EX_FN};
    tmp.u.fn.fn = fn;
    tmp.u.fn.n = n;
    tmp.u.fn.args = v;
    r = intern(&tmp);
    if (v != args)
        free(v);
    return r;
}

Ex *ex_fn1(FnId fn, Ex *a) { return ex_fn(fn, 1, &a); }

/* }==== */
