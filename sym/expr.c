/* sym/expr.c - interning and the canonical constructors of sums, products,
 * powers and functions.  See expr.h. */
#include "expr.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

Ex *ex_zero, *ex_one;

/* ---- the intern table: open addressing, grown at load 1/2 ---- */

static Ex **table;
static size_t table_cap, table_n;
static int next_id = 1;

int ex_node_count(void) { return next_id - 1; }

static uint64_t mix(uint64_t h, uint64_t v)
{
    h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    return h;
}

static uint64_t num_hash(Num n)
{
    if (n.flt) {
        uint64_t bits;
        double f = n.f == 0 ? 0.0 : n.f;      /* -0 and 0 are one number */
        memcpy(&bits, &f, sizeof bits);
        return mix(0xf1, bits);
    }
    return mix(mix(0x4a, (uint64_t)n.p), (uint64_t)n.q);
}

static uint64_t node_hash(const Ex *e)
{
    uint64_t h = mix(0x51ed270b27a1d3f5ull, (uint64_t)e->kind);
    switch (e->kind) {
    case EX_NUM: return mix(h, num_hash(e->u.num));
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
    case EX_NUM: return num_eq(a->u.num, b->u.num);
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
    Ex **t = arena_track(xcalloc(cap, sizeof *t));
    for (size_t i = 0; i < table_cap; i++) {
        Ex *e = table[i];
        if (!e)
            continue;
        size_t j = e->hash & (cap - 1);
        while (t[j])
            j = (j + 1) & (cap - 1);
        t[j] = e;
    }
    table = t;                  /* the old table stays tracked and goes with the arena */
    table_cap = cap;
}

/* Return the interned node equal to *tmp, copying it (and its arrays) if new. */
static Ex *intern(Ex *tmp)
{
    tmp->hash = node_hash(tmp);
    if (2 * (table_n + 1) > table_cap)
        grow();
    size_t j = tmp->hash & (table_cap - 1);
    for (Ex *e; (e = table[j]); j = (j + 1) & (table_cap - 1))
        if (e->hash == tmp->hash && node_eq(e, tmp))
            return e;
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
    table[j] = e;
    table_n++;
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

int ex_is_num(const Ex *e) { return e->kind == EX_NUM; }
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

/* ---- sums ---- */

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

/* the product without its numeric coefficient */
static Ex *mul_rest(Ex *m)
{
    if (m->u.mul.n == 1 && num_is_one(m->u.mul.exps[0]))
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
        if (!num_is_one(e->u.mul.coef)) {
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

/* sort, merge like terms, drop zeros */
static void acc_merge(Acc *a)
{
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

/* If term is rest*f(arg)^2 (f = sin or cos), return rest and set *arg. */
static Ex *split_square(Ex *term, FnId f, Ex **arg)
{
    if (term->kind != EX_MUL)
        return NULL;
    for (int i = 0; i < term->u.mul.n; i++) {
        Ex *b = term->u.mul.bases[i];
        if (b->kind == EX_FN && b->u.fn.fn == f && num_is_int(term->u.mul.exps[i]) && term->u.mul.exps[i].p == 2) {
            *arg = b->u.fn.args[0];
            return ex_div(term, ex_powi(b, 2));
        }
    }
    return NULL;
}

/* c*R*sin(a)^2 + c*R*cos(a)^2 -> c*R, wherever the pair appears in the sum */
static int collapse_pythagoras(Acc *a)
{
    for (int i = 0; i < a->n; i++) {
        Ex *arg;
        Ex *rest = split_square(a->v[i].e, FN_SIN, &arg);
        if (!rest)
            continue;
        Ex *partner = ex_mul(rest, ex_powi(ex_fn1(FN_COS, arg), 2));
        Num want = a->v[i].c;
        if (partner->kind == EX_MUL && !num_is_one(partner->u.mul.coef)) {
            want = num_mul(want, num_inv(partner->u.mul.coef));
            partner = mul_rest(partner);
        }
        for (int j = 0; j < a->n; j++) {
            if (j == i || a->v[j].e != partner || !num_eq(a->v[j].c, want))
                continue;
            Num c = a->v[i].c;
            int hi = i > j ? i : j, lo = i > j ? j : i;
            a->v[hi] = a->v[--a->n];
            a->v[lo] = a->v[--a->n];
            add_term(a, rest, c);
            return 1;
        }
    }
    return 0;
}

static Ex *acc_build(Acc *a)
{
    acc_merge(a);
    while (collapse_pythagoras(a))
        acc_merge(a);
    Ex *r;
    if (a->n == 0)
        r = ex_num(a->coef);
    else if (a->n == 1 && num_is_zero(a->coef))
        r = scale(a->v[0].e, a->v[0].c);
    else {
        Ex tmp = {.kind = EX_ADD};
        tmp.u.add.coef = a->coef;
        tmp.u.add.n = a->n;
        tmp.u.add.terms = xmalloc((size_t)a->n * sizeof(Ex *));
        tmp.u.add.coefs = xmalloc((size_t)a->n * sizeof(Num));
        for (int i = 0; i < a->n; i++) {
            tmp.u.add.terms[i] = a->v[i].e;
            tmp.u.add.coefs[i] = a->v[i].c;
        }
        r = intern(&tmp);
        free(tmp.u.add.terms);
        free(tmp.u.add.coefs);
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

/* ---- products ---- */

static void mul_factor(Acc *a, Ex *e, Num k);

/* (b^k) raised to the power p combines to b^(k*p) when p is an integer or
 * -1 < k <= 1 (no sign is assumed: (x^2)^(1/2) stays as it is) */
static int combines(Num k, Num p)
{
    if (num_is_int(p))
        return 1;
    double v = num_val(k);
    return v > -1 && v <= 1;
}

static void mul_factor(Acc *a, Ex *e, Num k)
{
    switch (e->kind) {
    case EX_NUM: {
        Num r;
        if (num_pow(e->u.num, k, &r)) {
            a->coef = num_mul(a->coef, r);
            return;
        }
        break;                              /* an irrational power of a number: keep it */
    }
    case EX_MUL: {
        int all = 1;
        for (int i = 0; i < e->u.mul.n && all; i++)
            all = combines(e->u.mul.exps[i], k);
        Num rc;
        if (all && num_is_int(k) && num_pow(e->u.mul.coef, k, &rc)) {
            a->coef = num_mul(a->coef, rc);
            for (int i = 0; i < e->u.mul.n; i++)
                acc_push(a, e->u.mul.bases[i], num_mul(e->u.mul.exps[i], k));
            return;
        }
        if (all && num_is_one(e->u.mul.coef)) {
            for (int i = 0; i < e->u.mul.n; i++)
                acc_push(a, e->u.mul.bases[i], num_mul(e->u.mul.exps[i], k));
            return;
        }
        break;
    }
    case EX_SYM: case EX_ADD: case EX_POW: case EX_FN:
        break;
    }
    acc_push(a, e, k);
}

static Ex *mul_build(Acc *a)
{
    acc_merge(a);
    /* numeric bases with merged exponents may now be exact (2^(1/2)*2^(1/2)) */
    int k = 0;
    for (int i = 0; i < a->n; i++) {
        Num r;
        if (a->v[i].e->kind == EX_NUM && num_pow(a->v[i].e->u.num, a->v[i].c, &r))
            a->coef = num_mul(a->coef, r);
        else
            a->v[k++] = a->v[i];
    }
    a->n = k;
    Ex *r;
    if (num_is_zero(a->coef) && !a->coef.flt)
        r = ex_zero;
    else if (a->n == 0)
        r = ex_num(a->coef);
    else if (a->n == 1 && num_is_one(a->v[0].c) && num_is_one(a->coef) && !a->coef.flt)
        r = a->v[0].e;
    else if (a->n == 1 && num_is_one(a->v[0].c) && a->v[0].e->kind == EX_ADD) {
        r = scale(a->v[0].e, a->coef);      /* numbers distribute over a sum */
    } else {
        Ex tmp = {.kind = EX_MUL};
        tmp.u.mul.coef = a->coef;
        tmp.u.mul.n = a->n;
        tmp.u.mul.bases = xmalloc((size_t)a->n * sizeof(Ex *));
        tmp.u.mul.exps = xmalloc((size_t)a->n * sizeof(Num));
        for (int i = 0; i < a->n; i++) {
            tmp.u.mul.bases[i] = a->v[i].e;
            tmp.u.mul.exps[i] = a->v[i].c;
        }
        r = intern(&tmp);
        free(tmp.u.mul.bases);
        free(tmp.u.mul.exps);
    }
    free(a->v);
    return r;
}

/* c*e, canonical */
static Ex *scale(Ex *e, Num c)
{
    if (num_is_one(c) && !c.flt)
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

Ex *ex_neg(Ex *x) { return scale(x, num_int(-1)); }

static int divzero;
int ex_divided_by_zero(void) { int d = divzero; divzero = 0; return d; }

Ex *ex_powi(Ex *x, int64_t k) { return ex_pow(x, ex_int(k)); }

Ex *ex_pow(Ex *x, Ex *y)
{
    if (y->kind == EX_NUM) {
        Num k = y->u.num;
        if (num_is_zero(k))
            return k.flt ? ex_float(1.0, NULL) : ex_one;
        if (num_is_one(k) && !k.flt)
            return x;
        if (x->kind == EX_NUM && num_is_zero(x->u.num) && num_sign(k) < 0) {
            divzero = 1;
            return ex_float(INFINITY, NULL);
        }
        Acc a = {num_int(1), 0, 0, NULL};
        mul_factor(&a, x, k);
        return mul_build(&a);
    }
    if (ex_is_one(x))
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

/* ---- functions ---- */

static const char *const fn_names[] = {
#define FN(id, name, cname, arity) name,
#include "fn_list.h"
#undef FN
};
static const char *const fn_cnames[] = {
#define FN(id, name, cname, arity) cname,
#include "fn_list.h"
#undef FN
};
static const int fn_arities[] = {
#define FN(id, name, cname, arity) arity,
#include "fn_list.h"
#undef FN
};

const char *fn_name(FnId fn) { return fn_names[fn]; }
const char *fn_cname(FnId fn) { return fn_cnames[fn]; }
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

Ex *ex_fn(FnId fn, int n, Ex **args)
{
    int allnum = 1, anyflt = 0;
    for (int i = 0; i < n; i++) {
        if (args[i]->kind != EX_NUM)
            allnum = 0;
        else if (args[i]->u.num.flt)
            anyflt = 1;
    }
    if (allnum) {
        double x[16];
        int m = n < 16 ? n : 16;
        for (int i = 0; i < m; i++)
            x[i] = num_val(args[i]->u.num);
        double v = fn_apply(fn, m, x);
        int exact = 0;
        switch (fn) {
        case FN_ABS: case FN_SIGN: case FN_MIN: case FN_MAX:
        case FN_FLOOR: case FN_CEIL: case FN_ROUND: case FN_INT:
            exact = 1;
            break;
        case FN_SIN: case FN_TAN: case FN_ASIN: case FN_ATAN: case FN_SINH: case FN_TANH:
            exact = x[0] == 0;
            break;
        case FN_COS: case FN_COSH: case FN_EXP:
            exact = x[0] == 0;
            break;
        case FN_LOG: case FN_LOG10:
            exact = x[0] == 1;
            break;
        case FN_ACOS: case FN_ATAN2: case FN_COUNT:
            break;
        }
        if (anyflt)
            return ex_float(v, NULL);
        if (exact) {
            if (fn == FN_ABS)
                return num_sign(args[0]->u.num) < 0 ? ex_neg(args[0]) : args[0];
            if (fn == FN_MIN || fn == FN_MAX) {
                Ex *best = args[0];
                for (int i = 1; i < n; i++)
                    if ((fn == FN_MIN) == (num_val(args[i]->u.num) < num_val(best->u.num)))
                        best = args[i];
                return best;
            }
            if (v == floor(v) && fabs(v) < 9e15)
                return ex_int((int64_t)v);
        }
    }
    if (n == 1 && negative(args[0])) {
        Ex *m = ex_neg(args[0]);
        switch (fn) {
        case FN_SIN: case FN_TAN: case FN_ASIN: case FN_ATAN: case FN_SINH: case FN_TANH:
            return ex_neg(ex_fn1(fn, m));
        case FN_COS: case FN_COSH: case FN_ABS:
            return ex_fn1(fn, m);
        case FN_ACOS: case FN_ATAN2: case FN_EXP: case FN_LOG: case FN_LOG10: case FN_SIGN:
        case FN_MIN: case FN_MAX: case FN_FLOOR: case FN_CEIL: case FN_ROUND: case FN_INT: case FN_COUNT:
            break;
        }
    }
    Ex tmp = {.kind = EX_FN};
    tmp.u.fn.fn = fn;
    tmp.u.fn.n = n;
    tmp.u.fn.args = args;
    return intern(&tmp);
}

Ex *ex_fn1(FnId fn, Ex *a) { return ex_fn(fn, 1, &a); }
