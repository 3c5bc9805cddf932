/* sym/expr_check.h - the canonical-form checker, compiled only with -DMGC_DEBUG
 * (as SymEngine's is_canonical).  sym/expr.c checks every new node with it in
 * debug builds (make sym-debug); tests define MGC_DEBUG before including this
 * header and call ex_check_canonical on their results.  Everything here is
 * static inline, so including it costs nothing where it is not used. */
#ifndef MGC_EXPR_CHECK_H
#define MGC_EXPR_CHECK_H

#ifdef MGC_DEBUG

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "expr.h"

static inline int exc_fail(FILE *err, const Ex *e, const char *why)
{
    if (err)
        fprintf(err, "mgc: non-canonical node #%d (kind %d): %s\n", e->id, (int)e->kind, why);
    return 0;
}

static inline int exc_exact_one(Num a) { return !a.flt && a.p == 1 && a.q == 1; }

static inline int exc_num_ok(Num a)
{
    if (a.flt)
        return !(a.f == 0 && signbit(a.f));
    if (a.q <= 0)
        return 0;
    int64_t x = a.p < 0 ? -a.p : a.p, y = a.q;
    while (y) {
        int64_t t = x % y;
        x = y;
        y = t;
    }
    return x == 1 || (a.p == 0 && a.q == 1);
}

static inline int exc_negative(const Ex *e)
{
    switch (e->kind) {
    case EX_NUM: return num_sign(e->u.num) < 0;
    case EX_MUL: return num_sign(e->u.mul.coef) < 0;
    case EX_ADD: return num_is_zero(e->u.add.coef) && num_sign(e->u.add.coefs[0]) < 0;
    case EX_SYM: case EX_POW: case EX_FN: return 0;
    }
    return 0;
}

/* The invariants of one node (see the comment at the top of sym/expr.c); its
 * children are assumed checked.  Prints the first violation to err (if not NULL). */
static inline int ex_check_node(const Ex *e, FILE *err)
{
    switch (e->kind) {
    case EX_NUM:
        return exc_num_ok(e->u.num) ? 1 : exc_fail(err, e, "number not reduced, or -0.0");
    case EX_SYM:
        return e->u.sym->node == e || e->u.sym->node == NULL ? 1 : exc_fail(err, e, "two nodes for one symbol");
    case EX_ADD: {
        int n = e->u.add.n;
        Num c = e->u.add.coef;
        if (n < 1 || (n == 1 && num_is_zero(c)))
            return exc_fail(err, e, "a sum of fewer than two parts");
        if (num_is_zero(c) && c.flt)
            return exc_fail(err, e, "a float zero constant in a sum");
        if (!exc_num_ok(c))
            return exc_fail(err, e, "bad constant");
        for (int i = 0; i < n; i++) {
            const Ex *t = e->u.add.terms[i];
            if (i > 0 && e->u.add.terms[i - 1]->id >= t->id)
                return exc_fail(err, e, "terms not sorted by id, or not merged");
            if (t->kind == EX_NUM || t->kind == EX_ADD)
                return exc_fail(err, e, "a number or a sum as a term");
            if (t->kind == EX_MUL && !exc_exact_one(t->u.mul.coef))
                return exc_fail(err, e, "a term with its own coefficient");
            if (num_is_zero(e->u.add.coefs[i]) || !exc_num_ok(e->u.add.coefs[i]))
                return exc_fail(err, e, "a zero or bad coefficient");
        }
        return 1;
    }
    case EX_MUL: {
        int n = e->u.mul.n;
        Num c = e->u.mul.coef;
        if (n < 1)
            return exc_fail(err, e, "an empty product");
        if (num_is_zero(c) || !exc_num_ok(c))
            return exc_fail(err, e, "a zero or bad coefficient");
        if (n == 1 && exc_exact_one(e->u.mul.exps[0]) && exc_exact_one(c))
            return exc_fail(err, e, "a lone factor");
        if (n == 1 && exc_exact_one(e->u.mul.exps[0]) && e->u.mul.bases[0]->kind == EX_ADD)
            return exc_fail(err, e, "a number times a sum (should distribute)");
        for (int i = 0; i < n; i++) {
            const Ex *b = e->u.mul.bases[i];
            Num k = e->u.mul.exps[i];
            if (i > 0 && e->u.mul.bases[i - 1]->id >= b->id)
                return exc_fail(err, e, "bases not sorted by id, or not merged");
            if (num_is_zero(k) || !exc_num_ok(k))
                return exc_fail(err, e, "a zero or bad exponent");
            if (k.flt && k.f == floor(k.f))
                return exc_fail(err, e, "an integral float exponent");
            if (b->kind == EX_NUM) {
                Num v = b->u.num;
                if ((v.flt || k.flt) && isfinite(pow(num_val(v), num_val(k))))
                    return exc_fail(err, e, "a float power of a number that folds");
                if (!v.flt && !k.flt && (num_is_int(k) || num_sign(k) < 0 || num_val(k) >= 1))
                    return exc_fail(err, e, "a numeric base with an exponent outside (0, 1)");
                if (!v.flt && v.p > 0 && v.q != 1)
                    return exc_fail(err, e, "a positive fraction as a base");
                if (c.flt && isfinite(pow(num_val(v), num_val(k))))
                    return exc_fail(err, e, "a numeric factor beside a float coefficient");
                for (int j = 2; !v.flt && v.p > 3 && v.q == 1 && j < 63; j++) {
                    Num r;
                    if (num_pow(v, num_rat(1, j), &r) && !r.flt && r.q == 1 && r.p > 1)
                        return exc_fail(err, e, "a perfect power as a base");
                }
            }
            if (b->kind == EX_ADD) {
                int flt = b->u.add.coef.flt;
                Num g = num_int(0);
                for (int j = 0; j < b->u.add.n; j++) {
                    Num c = b->u.add.coefs[j];
                    flt |= c.flt;
                    if (!flt)
                        g = j == 0 ? (num_sign(c) < 0 ? num_neg(c) : c) : num_gcd(g, num_sign(c) < 0 ? num_neg(c) : c);
                }
                if (!flt && !num_is_zero(b->u.add.coef))
                    g = num_gcd(g, num_sign(b->u.add.coef) < 0 ? num_neg(b->u.add.coef) : b->u.add.coef);
                for (int j = 0; j < b->u.add.n && !flt; j++)
                    flt = !num_quotient_fits(b->u.add.coefs[j], g);    /* too big to normalize */
                if (!flt && !num_quotient_fits(b->u.add.coef, g))
                    flt = 1;
                if (!flt && !exc_exact_one(g))
                    return exc_fail(err, e, "a sum as a factor that is not primitive");
                if (!flt && num_is_int(k) && num_sign(b->u.add.coefs[0]) < 0)
                    return exc_fail(err, e, "an integer power of a sum with a negative first coefficient");
            }
            if (b->kind == EX_MUL) {
                if (num_is_int(k))
                    return exc_fail(err, e, "an integer power of a product");
                Num bc = b->u.mul.coef;
                if (!exc_exact_one(bc) && num_sign(bc) > 0)
                    return exc_fail(err, e, "a power of a product with a positive coefficient");
                if (exc_exact_one(bc) && b->u.mul.n == 1) {
                    double v = num_val(b->u.mul.exps[0]);
                    if (v > -1 && v <= 1)
                        return exc_fail(err, e, "a power of a power that combines");
                }
            }
        }
        return 1;
    }
    case EX_POW:
        if (e->u.pow.exp->kind == EX_NUM)
            return exc_fail(err, e, "a numeric exponent outside a product");
        if (e->u.pow.base->kind == EX_NUM && exc_exact_one(e->u.pow.base->u.num))
            return exc_fail(err, e, "1^x");
        return 1;
    case EX_FN: {
        FnId fn = e->u.fn.fn;
        int want = fn_arity(fn);
        if ((want >= 0 && e->u.fn.n != want) || (want < 0 && e->u.fn.n < 2))
            return exc_fail(err, e, "wrong number of arguments");
        if (e->u.fn.n == 1 && exc_negative(e->u.fn.args[0])) {
            switch (fn) {
            case FN_SIN: case FN_TAN: case FN_ASIN: case FN_ATAN: case FN_SINH: case FN_TANH:
            case FN_SIGN: case FN_ROUND: case FN_INT: case FN_COS: case FN_COSH: case FN_ABS:
                return exc_fail(err, e, "an odd or even function of a negative argument");
            case FN_ACOS: case FN_ATAN2: case FN_EXP: case FN_LOG: case FN_LOG10:
            case FN_MIN: case FN_MAX: case FN_FLOOR: case FN_CEIL: case FN_COUNT:
                break;
            }
        }
        if (fn == FN_MIN || fn == FN_MAX)
            for (int i = 1; i < e->u.fn.n; i++)
                if (e->u.fn.args[i - 1]->id >= e->u.fn.args[i]->id)
                    return exc_fail(err, e, "min/max arguments not sorted or repeated");
        return 1;
    }
    }
    return exc_fail(err, e, "unknown kind");
}

/* the i-th child of a node, for the walk */
static inline int exc_nchildren(const Ex *e)
{
    switch (e->kind) {
    case EX_ADD: return e->u.add.n;
    case EX_MUL: return e->u.mul.n;
    case EX_FN: return e->u.fn.n;
    case EX_POW: return 2;
    case EX_NUM: case EX_SYM: break;
    }
    return 0;
}

static inline Ex *exc_child(const Ex *e, int i)
{
    switch (e->kind) {
    case EX_ADD: return e->u.add.terms[i];
    case EX_MUL: return e->u.mul.bases[i];
    case EX_FN: return e->u.fn.args[i];
    case EX_POW: return i ? e->u.pow.exp : e->u.pow.base;
    case EX_NUM: case EX_SYM: break;
    }
    return NULL;
}

/* a set of node ids (open addressing), for the walk */
typedef struct ExcSet { int *v; size_t cap, n; } ExcSet;

static inline int exc_set_add(ExcSet *s, int id)        /* 1 if id was not there */
{
    if (2 * (s->n + 1) > s->cap) {
        ExcSet g = {calloc(s->cap ? 2 * s->cap : 256, sizeof(int)), s->cap ? 2 * s->cap : 256, 0};
        if (!g.v)
            abort();
        for (size_t i = 0; i < s->cap; i++)
            if (s->v[i])
                exc_set_add(&g, s->v[i]);
        free(s->v);
        *s = g;
    }
    size_t j = ((size_t)id * 2654435761u) & (s->cap - 1);
    for (; s->v[j]; j = (j + 1) & (s->cap - 1))
        if (s->v[j] == id)
            return 0;
    s->v[j] = id;
    s->n++;
    return 1;
}

/* Every node reachable from e (not through definitions) is interned and canonical.
 * Prints the first violation to stderr; returns 1 if there is none. */
static inline int ex_check_canonical(Ex *e)
{
    int ok = 1;
    size_t top = 0, scap = 64;
    ExcSet seen = {NULL, 0, 0};
    Ex **stack = malloc(scap * sizeof *stack);
    if (!stack)
        abort();
    stack[top++] = e;
    while (top > 0 && ok) {
        Ex *x = stack[--top];
        if (!exc_set_add(&seen, x->id))
            continue;
        if (!ex_is_interned(x)) {
            exc_fail(stderr, x, "not interned (or its hash is stale)");
            ok = 0;
            break;
        }
        if (!ex_check_node(x, stderr)) {
            fprintf(stderr, "     the node: %s\n", ex_to_text(x));
            ok = 0;
            break;
        }
        int k = exc_nchildren(x);
        if (top + (size_t)k > scap) {
            scap = 2 * (top + (size_t)k);
            Ex **s2 = realloc(stack, scap * sizeof *stack);
            if (!s2)
                abort();
            stack = s2;
        }
        for (int i = 0; i < k; i++)
            stack[top++] = exc_child(x, i);
    }
    free(seen.v);
    free(stack);
    return ok;
}

#endif /* MGC_DEBUG */
#endif
