/* tests/unit/test_sym_property.c - property tests of the symbolic core over
 * thousands of random expressions built from the smooth functions of
 * language.md 8 (sin cos tan asin acos atan atan2 sinh cosh tanh exp log sqrt,
 * integer, rational and symbolic powers), generated only where they are
 * defined (log and sqrt of shifted positives such as 3/2 + u^2, asin of
 * 9/10*tanh(u), tan of a bounded argument, ...), so any point is away from the
 * poles and branch cuts:
 *   - D(e, x) agrees with a central finite difference, Richardson-extrapolated
 *     (steps h, h/2, h/4 with h = 1e-3*(1+|x|)), within 1e-7*(1 + |D|);
 *   - Dt(e) agrees with the chain rule written out, sum D(e, q)*q' + D(e, t),
 *     with q running over the variables and their derivatives in e;
 *   - the canonical form: every result passes ex_check_canonical; rebuilding a
 *     node from its parts gives the same node; sums and products are the same
 *     node whatever the order of their operands; e - e is 0 and e/e is 1;
 *     Expand, Factor, Collect and Explicit keep the value.
 * Deterministic (fixed seed); prints its counts. */
#define MGC_DEBUG 1
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "expr.h"
#include "expr_check.h"

enum { NEXPR = 5000, MAXDEPTH = 5 };

static int fails;
#define FAIL(...) do { if (fails++ < 20) { printf("FAIL: "); printf(__VA_ARGS__); printf("\n"); } } while (0)

/* ---- a deterministic generator (xorshift64*) ---- */
static uint64_t rng = 0x9e3779b97f4a7c15ull;
static uint64_t next(void)
{
    rng ^= rng >> 12;
    rng ^= rng << 25;
    rng ^= rng >> 27;
    return rng * 0x2545f4914f6cdd1dull;
}
static int pick(int n) { return (int)(next() % (uint64_t)n); }
static double uniform(double lo, double hi) { return lo + (hi - lo) * (double)(next() >> 11) / 9007199254740992.0; }

/* ---- symbols: constants x, y, z; variables q1, q2 and q1'; t; a name W ---- */
static Sym *sx, *sy, *sz, *sq1, *sq2, *sq1d, *sW;
static Sym *pool[8];
static int npool;

static Sym *next_deriv(Sym *s)
{
    if (!s->deriv) {
        char name[64];
        snprintf(name, sizeof name, "%s'", s->name);
        s->deriv = sym_new(name, s->kind, s->order + 1, s->base);
    }
    return s->deriv;
}

/* values by symbol id */
static double val[256];
static double value(Sym *s, void *ctx)
{
    (void)ctx;
    return s->kind == SYM_PI ? 3.14159265358979323846 : val[s->id];
}

static void random_point(void)
{
    for (int i = 0; i < 256; i++)
        val[i] = uniform(-1.5, 1.5);
}

/* ---- the generator ---- */
static Ex *gen(int depth);

/* bounded in (-1, 1) */
static Ex *bounded(Ex *a)
{
    switch (pick(3)) {
    case 0: return ex_fn1(FN_TANH, a);
    case 1: return ex_fn1(FN_SIN, a);
    default: return ex_div(a, ex_add(ex_one, ex_powi(a, 2)));
    }
}

/* positive, at least 1/2 */
static Ex *positive(Ex *a)
{
    switch (pick(4)) {
    case 0: return ex_add(ex_rat(3, 2), ex_powi(a, 2));
    case 1: return ex_add(ex_float(1.25, "1.25"), ex_powi(a, 2));
    case 2: return ex_fn1(FN_EXP, bounded(a));
    default: return ex_add(ex_rat(1, 2), ex_powi(bounded(a), 2));
    }
}

static Ex *leaf(void)
{
    int k = pick(10);
    if (k < 7)
        return ex_sym(pool[pick(npool)]);
    if (k == 7)
        return ex_int(pick(7) - 3);
    if (k == 8)
        return ex_rat(pick(9) - 4, pick(4) + 2);
    static const char *const floats[] = {"0.75", "1.25", "2.5", "0.1"};
    const char *f = floats[pick(4)];
    return ex_float(atof(f), f);
}

static Ex *gen(int depth)
{
    if (depth == 0 || (depth < MAXDEPTH && pick(5) == 0))     /* the top is never a leaf */
        return leaf();
    Ex *a = gen(depth - 1);
    static const int64_t rp[] = {1, 1, -1, 3, -2, 5}, rq[] = {2, 3, 2, 2, 3, 4};
    int r;
    switch (pick(22)) {
    case 0: case 1: return ex_add(a, gen(depth - 1));
    case 2: return ex_sub(a, gen(depth - 1));
    case 3: case 4: return ex_mul(a, gen(depth - 1));
    case 5: return ex_div(a, positive(gen(depth - 1)));
    case 6: return ex_powi(a, 2 + pick(2));
    case 7: return ex_powi(positive(a), -1 - pick(2));
    case 8: r = pick(6); return ex_pow(positive(a), ex_rat(rp[r], rq[r]));
    case 9: return ex_pow(positive(a), bounded(gen(depth - 1)));       /* a symbolic exponent */
    case 10: return ex_fn1(FN_SIN, a);
    case 11: return ex_fn1(FN_COS, a);
    case 12: return ex_fn1(FN_TAN, bounded(a));
    case 13: return ex_fn1(FN_ASIN, ex_mul(ex_rat(9, 10), bounded(a)));
    case 14: return ex_fn1(FN_ACOS, ex_mul(ex_rat(9, 10), bounded(a)));
    case 15: return ex_fn1(FN_ATAN, a);
    case 16: {
        Ex *v[2] = {a, positive(gen(depth - 1))};
        if (pick(2)) {                                  /* atan2(P, a) is away from the cut too */
            Ex *t = v[0];
            v[0] = v[1];
            v[1] = t;
        }
        return ex_fn(FN_ATAN2, 2, v);
    }
    case 17: return ex_fn1(FN_SINH, bounded(a));
    case 18: return ex_fn1(FN_COSH, bounded(a));
    case 19: return ex_fn1(FN_TANH, a);
    case 20: return pick(2) ? ex_fn1(FN_EXP, bounded(a)) : ex_fn1(FN_LOG, positive(a));
    default: return ex_pow(positive(a), ex_rat(1, 2));             /* sqrt */
    }
}

/* ---- finite differences ---- */
static double at(Ex *e, Sym *x, double dx)
{
    double keep = val[x->id];
    val[x->id] = keep + dx;
    double v = ex_eval(e, value, NULL);
    val[x->id] = keep;
    return v;
}

static double central(Ex *e, Sym *x, double h) { return (at(e, x, h) - at(e, x, -h)) / (2 * h); }

/* Richardson extrapolation of the central difference; *err estimates its error */
static double richardson(Ex *e, Sym *x, double *err)
{
    double h = 1e-3 * (1 + fabs(val[x->id]));
    double d1 = central(e, x, h), d2 = central(e, x, h / 2), d4 = central(e, x, h / 4);
    double r1 = (4 * d2 - d1) / 3, r2 = (4 * d4 - d2) / 3;
    double r = (16 * r2 - r1) / 15;
    *err = fabs(r - r2);
    return r;
}

static int exact_orders, checked, dcompared, drejected, dtcompared, dtsame, rebuilt, orders, expands, factors;

static void check_canon(Ex *e, const char *what)
{
    checked++;
    if (!ex_check_canonical(e))
        FAIL("%s is not canonical: %s", what, ex_to_text(e));
}

/* does e hold a float anywhere (floats are not associative, and 0.75/0.75 is 1.0)? */
static int has_float(Ex *e)
{
    switch (e->kind) {
    case EX_NUM: return e->u.num.flt;
    case EX_SYM: return 0;
    case EX_ADD:
        if (e->u.add.coef.flt)
            return 1;
        for (int i = 0; i < e->u.add.n; i++)
            if (e->u.add.coefs[i].flt || has_float(e->u.add.terms[i]))
                return 1;
        return 0;
    case EX_MUL:
        if (e->u.mul.coef.flt)
            return 1;
        for (int i = 0; i < e->u.mul.n; i++)
            if (e->u.mul.exps[i].flt || has_float(e->u.mul.bases[i]))
                return 1;
        return 0;
    case EX_POW: return has_float(e->u.pow.base) || has_float(e->u.pow.exp);
    case EX_FN:
        for (int i = 0; i < e->u.fn.n; i++)
            if (has_float(e->u.fn.args[i]))
                return 1;
        return 0;
    }
    return 0;
}

/* the same node, or (with floats about) the same value */
static int same(Ex *a, Ex *b, int flt)
{
    if (a == b)
        return 1;
    if (!flt)
        return 0;
    random_point();
    double x = ex_eval(a, value, NULL), y = ex_eval(b, value, NULL);
    return fabs(x - y) <= 1e-12 * (1 + fabs(x) + fabs(y));
}

static Ex *identity_map(Sym *s, void *ctx)
{
    (void)s;
    (void)ctx;
    return NULL;
}

static void test_d(Ex *e, Sym *x)
{
    Ex *d = ex_diff(e, x);
    check_canon(d, "D(e, x)");
    for (int tries = 0; tries < 4; tries++) {
        random_point();
        double err, fd = richardson(e, x, &err), dv = ex_eval(d, value, NULL);
        if (!isfinite(fd) || !isfinite(dv) || err > 1e-8 * (1 + fabs(fd))) {
            drejected++;                        /* the reference is not accurate here: another point */
            continue;
        }
        dcompared++;
        if (fabs(dv - fd) > 1e-7 * (1 + fabs(dv)))
            FAIL("D(e, %s) = %.15g, finite difference %.15g (error estimate %.2g)\n     e = %s\n     D = %s",
                 x->name, dv, fd, err, ex_to_text(e), ex_to_text(d));
        return;
    }
}

static void test_dt(Ex *e)
{
    Ex *dt = ex_dt(e);
    check_canon(dt, "Dt(e)");
    Sym *vars[3] = {sq1, sq2, sq1d};
    Ex *chain = ex_diff(e, sym_t());
    for (int i = 0; i < 3; i++)
        chain = ex_add(chain, ex_mul(ex_diff(e, vars[i]), ex_sym(next_deriv(vars[i]))));
    dtsame += chain == dt;
    for (int k = 0; k < 2; k++) {
        random_point();
        double a = ex_eval(dt, value, NULL), b = ex_eval(chain, value, NULL);
        dtcompared++;
        if (!(fabs(a - b) <= 1e-9 * (1 + fabs(a) + fabs(b))))
            FAIL("Dt(e) = %.15g, chain rule %.15g\n     e = %s\n     Dt = %s\n     chain = %s", a, b,
                 ex_to_text(e), ex_to_text(dt), ex_to_text(chain));
    }
}

static void same_value(Ex *a, Ex *b, const char *what, Ex *e)
{
    random_point();
    double x = ex_eval(a, value, NULL), y = ex_eval(b, value, NULL);
    if (!(fabs(x - y) <= 1e-9 * (1 + fabs(x) + fabs(y))))
        FAIL("%s changed the value: %.15g vs %.15g\n     e = %s\n     result = %s", what, x, y, ex_to_text(e),
             ex_to_text(b));
}

int main(void)
{
    clock_t start = clock();
    ex_init();
    ex_set_deriv_hook(next_deriv);
    sx = sym_new("x", SYM_CONST, 0, NULL);
    sy = sym_new("y", SYM_CONST, 0, NULL);
    sz = sym_new("z", SYM_CONST, 0, NULL);
    sq1 = sym_new("q1", SYM_VAR, 0, NULL);
    sq2 = sym_new("q2", SYM_VAR, 0, NULL);
    sq1d = next_deriv(sq1);
    next_deriv(sq2);
    next_deriv(sq1d);
    sW = sym_new("W", SYM_NAME, 0, NULL);
    sW->def = ex_add(ex_mul(ex_fn1(FN_SIN, ex_sym(sq1)), ex_sym(sq2)), ex_sym(sx));
    ex_defs_changed();
    Sym *p[] = {sx, sy, sz, sq1, sq2, sq1d, sym_t(), sW};
    npool = (int)(sizeof p / sizeof p[0]);
    memcpy(pool, p, sizeof p);
    Sym *dvars[] = {sx, sq1, sq2, sq1d, sym_t()};
    int n0 = ex_node_count();

    for (int i = 0; i < NEXPR; i++) {
        Ex *e = gen(MAXDEPTH);
        check_canon(e, "e");
        /* rebuilding from the parts gives the node back */
        rebuilt++;
        if (ex_subst(e, identity_map, NULL) != e)
            FAIL("rebuilding changes the node: %s -> %s", ex_to_text(e), ex_to_text(ex_subst(e, identity_map, NULL)));
        /* order does not matter; e - e and e/e */
        Ex *f = gen(2), *g = gen(2);
        int flt = has_float(e) || has_float(f) || has_float(g);
        orders++;
        exact_orders += !flt;
        if (!same(ex_add(ex_add(e, f), g), ex_add(g, ex_add(f, e)), flt)
            || !same(ex_mul(ex_mul(e, f), g), ex_mul(g, ex_mul(f, e)), flt) || !same(ex_sub(ex_add(e, f), f), e, flt))
            FAIL("order matters: e = %s, f = %s, g = %s", ex_to_text(e), ex_to_text(f), ex_to_text(g));
        if (!ex_is_zero(ex_sub(e, e)) || (!ex_is_zero(e) && !same(ex_div(e, e), ex_one, flt)))
            FAIL("e - e or e/e: %s", ex_to_text(e));
        /* D against finite differences, for two of the symbols; Dt against the chain rule */
        test_d(e, dvars[pick(5)]);
        test_d(e, dvars[pick(5)]);
        test_dt(e);
        /* the reshaping commands keep the value */
        if (i % 3 == 0) {
            Sym *cv[2] = {sq1, sq2};
            Ex *fe = ex_factor(e), *ce = ex_collect(e, 2, cv), *xe = ex_explicit(e);
            check_canon(fe, "Factor(e)");
            check_canon(ce, "Collect(e)");
            same_value(e, fe, "Factor", e);
            same_value(e, ce, "Collect", e);
            same_value(e, xe, "Explicit", e);
            factors++;
            if (ex_dag_size(1, &e) < 40) {
                Ex *xp = ex_expand(e);
                check_canon(xp, "Expand(e)");
                same_value(e, xp, "Expand", e);
                expands++;
            }
        }
    }
    double secs = (double)(clock() - start) / CLOCKS_PER_SEC;
    printf("sym property: %d expressions (depth <= %d), %d canonical checks, %d rebuilt, %d order checks "
           "(%d float-free, as identical nodes)\n", NEXPR, MAXDEPTH, checked, rebuilt, orders, exact_orders);
    printf("  D vs Richardson central differences: %d compared, %d points rejected as ill-conditioned\n", dcompared,
           drejected);
    printf("  Dt vs chain rule: %d compared (%d of %d expressions the very same node)\n", dtcompared, dtsame, NEXPR);
    printf("  Factor/Collect/Explicit: %d, Expand: %d; %d nodes created; %.2f s; %d failed\n", factors, expands,
           ex_node_count() - n0, secs, fails);
    arena_free_all();
    return fails != 0;
}
