/* tests/unit/test_sym.c - canonical form, exact arithmetic, D and Dt, printing,
 * Factor and Collect.  Every result is also run through ex_check_canonical. */
#define MGC_DEBUG 1
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "expr.h"
#include "expr_check.h"

static int fails, checks;

#define CHECK(cond, ...) do { checks++; if (!(cond)) { fails++; printf("FAIL %s:%d: ", __FILE__, __LINE__); printf(__VA_ARGS__); printf("\n"); } } while (0)
static Ex *canon(Ex *e, int line)
{
    checks++;
    if (!ex_check_canonical(e)) {
        fails++;
        printf("FAIL %s:%d: not canonical: %s\n", __FILE__, line, ex_to_text(e));
    }
    return e;
}
#define C(e) canon((e), __LINE__)
#define SAME(a, b) CHECK(C(a) == C(b), "%s  !=  %s", ex_to_text(a), ex_to_text(b))
#define TEXT(e, s) CHECK(strcmp(ex_to_text(C(e)), s) == 0, "text '%s', expected '%s'", ex_to_text(e), s)
#define CTEXT(e, s) CHECK(strcmp(ex_to_c(C(e), cname, NULL), s) == 0, "C '%s', expected '%s'", ex_to_c(e, cname, NULL), s)
#define EQUAL(a, b) CHECK(expr_is_zero_numeric(ex_sub(C(a), C(b)), 4), "%s  is not equal to  %s", ex_to_text(a), ex_to_text(b))

static const char *cname(Sym *s, void *ctx)
{
    (void)ctx;
    return s->name;
}

static Sym *derivs[64];
static Sym *next_deriv(Sym *s)
{
    if (!s->deriv) {
        char name[64];
        snprintf(name, sizeof name, "%s'", s->name);
        s->deriv = sym_new(name, s->kind, s->order + 1, s->base);
    }
    (void)derivs;
    return s->deriv;
}

int main(void)
{
    ex_init();
    ex_set_deriv_hook(next_deriv);
    Sym *sx = sym_new("x", SYM_VAR, 0, NULL), *sy = sym_new("y", SYM_VAR, 0, NULL);
    Sym *sL = sym_new("L", SYM_CONST, 0, NULL), *sq = sym_new("q", SYM_VAR, 0, NULL);
    Ex *x = ex_sym(sx), *y = ex_sym(sy), *L = ex_sym(sL), *q = ex_sym(sq);

    SAME(ex_add(x, y), ex_add(y, x));
    SAME(ex_mul(x, y), ex_mul(y, x));
    SAME(ex_mul(x, x), ex_powi(x, 2));
    SAME(ex_sub(ex_sub(ex_mul(ex_int(2), x), x), x), ex_zero);
    SAME(ex_add(ex_add(x, y), ex_neg(x)), y);
    SAME(ex_div(ex_mul(x, y), y), x);
    /* (x^2)^(1/2) is not x: no sign is assumed */
    Ex *r = ex_pow(ex_powi(x, 2), ex_rat(1, 2));
    CHECK(r != x && r != ex_fn1(FN_ABS, x), "(x^2)^(1/2) = %s", ex_to_text(r));
    TEXT(r, "sqrt(x^2)");
    SAME(ex_pow(ex_pow(x, ex_rat(1, 2)), ex_int(2)), x);
    /* sin(q)^2*L^2 + cos(q)^2*L^2 = L^2 */
    Ex *s2 = ex_mul(ex_powi(ex_fn1(FN_SIN, q), 2), ex_powi(L, 2));
    Ex *c2 = ex_mul(ex_powi(ex_fn1(FN_COS, q), 2), ex_powi(L, 2));
    SAME(ex_add(s2, c2), ex_powi(L, 2));
    SAME(ex_add(ex_add(s2, x), c2), ex_add(ex_powi(L, 2), x));
    /* exact rationals */
    SAME(ex_add(ex_rat(1, 3), ex_rat(2, 3)), ex_one);
    SAME(ex_pow(ex_int(2), ex_int(-3)), ex_rat(1, 8));
    SAME(ex_pow(ex_int(4), ex_rat(1, 2)), ex_int(2));
    ex_clear_overflow();
    Ex *big = ex_pow(ex_int(10), ex_int(30));
    CHECK(ex_overflowed(), "10^30 did not report an overflow (%s)", ex_to_text(big));
    ex_clear_overflow();
    /* numbers distribute over sums */
    SAME(ex_mul(ex_int(2), ex_add(x, y)), ex_add(ex_mul(ex_int(2), x), ex_mul(ex_int(2), y)));
    /* odd and even functions */
    SAME(ex_fn1(FN_SIN, ex_neg(q)), ex_neg(ex_fn1(FN_SIN, q)));
    SAME(ex_fn1(FN_COS, ex_neg(q)), ex_fn1(FN_COS, q));
    /* D */
    SAME(ex_diff(ex_powi(x, 3), sx), ex_mul(ex_int(3), ex_powi(x, 2)));
    SAME(ex_diff(ex_fn1(FN_SIN, ex_mul(x, y)), sx), ex_mul(y, ex_fn1(FN_COS, ex_mul(x, y))));
    SAME(ex_diff(ex_mul(x, y), sy), x);
    /* Dt through derivatives */
    Ex *xp = ex_sym(next_deriv(sx));
    SAME(ex_dt(ex_powi(x, 2)), ex_mul(ex_int(2), ex_mul(x, xp)));
    SAME(ex_dt(ex_sym(sym_t())), ex_one);
    SAME(ex_dt(L), ex_zero);
    /* printing */
    TEXT(ex_sub(ex_mul(x, ex_powi(y, 2)), ex_div(ex_mul(L, q), ex_powi(x, 2))), "-L*q/x^2 + x*y^2");
    TEXT(ex_mul(ex_rat(1, 2), x), "x/2");
    /* numeric zero test */
    CHECK(expr_is_zero_numeric(ex_sub(ex_fn1(FN_TAN, q), ex_div(ex_fn1(FN_SIN, q), ex_fn1(FN_COS, q))), 5), "tan - sin/cos");
    CHECK(!expr_is_zero_numeric(ex_sub(x, y), 5), "x - y is not zero");
    /* linearity */
    Ex *a, *b;
    CHECK(ex_linear(ex_add(ex_mul(L, x), y), sx, &a, &b) && a == L && b == y, "linear");
    CHECK(!ex_linear(ex_mul(x, x), sx, &a, &b), "x^2 is not linear in x");

    /* ---- corner cases of the canonical form ---- */
    Ex *h = ex_rat(1, 2), *pi = ex_sym(sym_pi());
    SAME(ex_add(ex_mul(ex_float(1.0, "1.0"), x), x), ex_mul(ex_float(2.0, NULL), x));   /* 1.0*x + x merge */
    SAME(ex_add(ex_add(x, y), ex_float(0.0, "0.0")), ex_add(x, y));                      /* x + y + 0.0 */
    CHECK(ex_is_zero(ex_mul(ex_float(0.0, "0.0"), x)), "0.0*x is 0");
    SAME(ex_float(-0.0, NULL), ex_float(0.0, NULL));
    SAME(ex_pow(ex_zero, ex_zero), ex_one);                                              /* 0^0 = 1, as pow */
    SAME(ex_pow(x, ex_float(0.0, NULL)), ex_one);
    ex_divided_by_zero();
    ex_pow(ex_zero, ex_int(-1));
    CHECK(ex_divided_by_zero(), "0^-1 divides by zero");
    ex_pow(ex_zero, ex_rat(-1, 2));
    CHECK(ex_divided_by_zero(), "0^(-1/2) divides by zero");
    /* negative bases with rational exponents are not folded (no real root is chosen) */
    TEXT(ex_pow(ex_int(-8), ex_rat(1, 3)), "(-8)^(1/3)");
    TEXT(ex_pow(ex_int(-8), ex_rat(4, 3)), "-8*(-8)^(1/3)");
    TEXT(ex_pow(ex_float(-2.0, "-2.0"), ex_float(0.5, "0.5")), "(-2)^(0.5)");
    /* numeric bases: integer part out, fractions split, perfect powers folded */
    SAME(ex_pow(ex_int(2), ex_rat(3, 2)), ex_mul(ex_int(2), ex_pow(ex_int(2), h)));
    SAME(ex_pow(h, h), ex_pow(ex_int(2), ex_rat(-1, 2)));
    SAME(ex_mul(ex_pow(ex_int(2), h), ex_pow(ex_int(2), h)), ex_int(2));
    SAME(ex_pow(ex_int(8), ex_rat(2, 3)), ex_int(4));
    SAME(ex_pow(ex_rat(4, 9), ex_rat(-1, 2)), ex_rat(3, 2));
    SAME(ex_pow(ex_int(4), ex_rat(1, 3)), ex_mul(ex_pow(ex_int(2), ex_rat(1, 3)), ex_pow(ex_int(2), ex_rat(1, 3))));
    SAME(ex_pow(ex_int(8), h), ex_mul(ex_int(2), ex_pow(ex_int(2), h)));
    SAME(ex_pow(ex_rat(9, 4), ex_rat(1, 3)), ex_mul(ex_pow(ex_int(3), ex_rat(2, 3)), ex_pow(ex_int(2), ex_rat(-2, 3))));
    TEXT(ex_mul(ex_float(0.25, "0.25"), ex_mul(ex_pow(ex_int(2), h), x)), "0.3535534*x");
    /* no sign assumed: fractional powers do not distribute over products */
    TEXT(ex_pow(ex_mul(x, y), h), "sqrt(x*y)");
    TEXT(ex_pow(ex_neg(x), h), "sqrt(-x)");
    SAME(ex_pow(ex_mul(ex_int(4), x), h), ex_mul(ex_int(2), ex_pow(x, h)));     /* 4 > 0 */
    SAME(ex_mul(ex_mul(ex_pow(ex_mul(x, y), h), ex_pow(ex_mul(x, y), h)), L), ex_mul(ex_mul(x, y), L));
    SAME(ex_powi(ex_pow(ex_powi(x, 2), h), 2), ex_powi(x, 2));
    SAME(ex_pow(ex_pow(x, h), ex_rat(1, 3)), ex_pow(x, ex_rat(1, 6)));
    CHECK(ex_pow(ex_pow(x, ex_int(-1)), h) != ex_pow(x, ex_rat(-1, 2)), "(1/x)^(1/2) is not x^(-1/2) on the principal branch");
    SAME(ex_mul(ex_pow(x, ex_float(2.0, "2.0")), ex_powi(x, -2)), ex_one);      /* x^2.0 is x^2 */
    SAME(ex_mul(ex_pow(x, ex_float(1.0, "1.0")), ex_int(2)), ex_mul(ex_int(2), x));
    /* exact values at multiples of pi */
    SAME(ex_fn1(FN_SIN, ex_div(pi, ex_int(6))), h);
    SAME(ex_fn1(FN_COS, ex_div(pi, ex_int(4))), ex_div(ex_pow(ex_int(2), h), ex_int(2)));
    SAME(ex_fn1(FN_COS, pi), ex_int(-1));
    SAME(ex_fn1(FN_TAN, ex_div(pi, ex_int(-3))), ex_neg(ex_pow(ex_int(3), h)));
    SAME(ex_fn1(FN_SIN, ex_mul(ex_int(90), ex_div(pi, ex_int(180)))), ex_one);
    /* functions of exact numbers fold exactly, or not at all */
    SAME(ex_fn1(FN_FLOOR, ex_rat(7, 2)), ex_int(3));
    SAME(ex_fn1(FN_ROUND, ex_rat(-5, 2)), ex_int(-3));
    SAME(ex_fn1(FN_INT, ex_rat(-7, 2)), ex_int(-3));
    SAME(ex_fn1(FN_FLOOR, ex_int(9007199254740993)), ex_int(9007199254740993));
    TEXT(ex_fn1(FN_ACOS, ex_float(2.0, "2.0")), "acos(2.0)");                  /* not nan */
    TEXT(ex_fn1(FN_SIN, ex_int(1)), "sin(1)");
    Ex *yxy[3] = {y, x, y}, *xy2[2] = {x, y};
    SAME(ex_fn(FN_MAX, 3, yxy), ex_fn(FN_MAX, 2, xy2));
    SAME(ex_fn1(FN_SIGN, ex_neg(x)), ex_neg(ex_fn1(FN_SIGN, x)));
    /* more Pythagoras: with further powers and in larger sums */
    Ex *sq_ = ex_fn1(FN_SIN, q), *cq = ex_fn1(FN_COS, q);
    SAME(ex_add(ex_powi(sq_, 3), ex_mul(sq_, ex_powi(cq, 2))), sq_);
    SAME(ex_add(ex_mul(ex_powi(sq_, 2), ex_powi(cq, 2)), ex_powi(cq, 4)), ex_powi(cq, 2));
    SAME(ex_add(ex_add(ex_mul(ex_int(3), ex_powi(sq_, 2)), x), ex_mul(ex_int(3), ex_powi(cq, 2))), ex_add(x, ex_int(3)));
    TEXT(ex_add(ex_mul(ex_int(2), ex_powi(sq_, 2)), ex_mul(ex_int(3), ex_powi(cq, 2))), "2*sin(q)^2 + 3*cos(q)^2");
    /* overflow is reported, not rounded */
    ex_clear_overflow();
    ex_mul(ex_rat(1, 3037000500), ex_rat(1, 3037000507));
    CHECK(ex_overflowed(), "a denominator over 2^63 sets the overflow flag");
    ex_clear_overflow();
    ex_add(ex_int(INT64_MAX), ex_one);
    CHECK(ex_overflowed(), "INT64_MAX + 1 sets the overflow flag");
    ex_clear_overflow();
    SAME(ex_add(ex_int(INT64_MAX), ex_int(-1)), ex_int(INT64_MAX - 1));
    CHECK(!ex_overflowed(), "no overflow");
    /* a sum as a factor is made primitive, unless its integer coefficients would not fit */
    SAME(ex_mul(ex_add(x, ex_rat(3, 2)), ex_powi(ex_add(ex_mul(ex_int(2), x), ex_int(3)), -1)), h);
    Ex *big_s = ex_add(ex_mul(ex_rat(1099511627777LL, 2), x), ex_mul(ex_rat(1, 1073741825LL), y));
    ex_clear_overflow();
    C(ex_mul(big_s, L));
    CHECK(!ex_overflowed(), "normalizing a sum factor must not overflow");
    Ex *neg_e = ex_div(ex_int(-1), ex_mul(ex_int(3), ex_add(ex_powi(ex_fn1(FN_SIN, q), 2), ex_rat(3, 2))));
    SAME(ex_div(neg_e, neg_e), ex_one);
    /* printing: MotionGenesis text and C */
    TEXT(ex_sub(ex_mul(h, x), ex_div(ex_rat(3, 2), y)), "x/2 - 3/(2*y)");
    TEXT(ex_neg(ex_div(ex_add(x, y), q)), "-(x+y)/q");
    TEXT(ex_mul(ex_float(0.5, "0.5"), x), "0.5*x");
    TEXT(ex_pow(ex_add(x, ex_one), ex_add(y, ex_one)), "(x+1)^(y+1)");
    TEXT(ex_pow(ex_int(-2), x), "(-2)^x");
    TEXT(ex_pow(x, ex_rat(-1, 2)), "1/sqrt(x)");
    TEXT(ex_mul(ex_rat(2, 3), ex_powi(x, 2)), "2*x^2/3");
    TEXT(ex_fn(FN_ATAN2, 2, xy2), "atan2(x,y)");
    TEXT(ex_add(ex_mul(x, ex_fn1(FN_SIN, ex_add(x, y))), ex_int(-1)), "x*sin(x+y) - 1");
    CTEXT(ex_sub(ex_mul(h, x), ex_div(ex_rat(3, 2), ex_powi(y, 2))), "x/2 - 3/(2*y*y)");
    CTEXT(ex_mul(ex_rat(1, 3), ex_pow(x, ex_rat(1, 3))), "pow(x, 1.0/3)/3");
    CTEXT(ex_div(x, ex_powi(ex_add(x, y), 2)), "x/((x + y)*(x + y))");
    CTEXT(ex_powi(x, 5), "pow(x, 5.0)");
    CTEXT(ex_rat(1, 3), "1.0/3");
    CTEXT(ex_mul(ex_float(6.67e-11, "6.67E-11"), x), "6.67E-11*x");
    /* Expand, Factor, Collect */
    Ex *pq = ex_mul(ex_add(ex_mul(L, x), y), ex_add(x, ex_mul(ex_int(3), y)));
    EQUAL(ex_expand(pq), pq);
    TEXT(ex_expand(ex_powi(ex_add(x, ex_one), 2)), "2*x + x^2 + 1");
    TEXT(ex_factor(ex_add(ex_mul(ex_int(2), ex_powi(x, 2)), ex_mul(ex_int(4), ex_mul(x, y)))), "2*x*(x+2*y)");
    TEXT(ex_factor(ex_add(ex_powi(x, -1), ex_powi(x, -2))), "(x+1)/x^2");
    TEXT(ex_factor(ex_sub(ex_mul(ex_int(-6), ex_mul(x, L)), ex_mul(ex_int(9), ex_mul(x, y)))), "-3*x*(3*y+2*L)");
    SAME(ex_factor(ex_add(x, ex_one)), ex_add(x, ex_one));
    Sym *xy[2] = {sx, sy};
    Ex *col = ex_collect(pq, 2, xy);
    TEXT(col, "3*y^2 + x^2*L + x*y*(3*L+1)");
    EQUAL(col, pq);
    Sym *ux[1] = {sx};
    Ex *quad = ex_add(ex_add(ex_mul(ex_mul(L, ex_powi(x, 2)), y), ex_mul(ex_mul(q, x), ex_fn1(FN_SIN, q))),
                      ex_add(ex_mul(ex_powi(x, 2), q), ex_mul(L, x)));
    TEXT(ex_collect(quad, 1, ux), "x*(L+q*sin(q)) + x^2*(q+y*L)");
    EQUAL(ex_collect(quad, 1, ux), quad);
    /* Explicit through shared names, Evaluate (substitution) */
    Sym *sa = sym_new("A", SYM_NAME, 0, NULL), *sb = sym_new("B", SYM_NAME, 0, NULL);
    sa->def = ex_mul(x, y);
    sb->def = ex_add(ex_sym(sa), ex_powi(ex_sym(sa), 2));
    ex_defs_changed();
    SAME(ex_explicit(ex_mul(ex_sym(sb), ex_sym(sa))), ex_mul(ex_add(ex_mul(x, y), ex_powi(ex_mul(x, y), 2)), ex_mul(x, y)));
    CHECK(ex_depends_on(ex_sym(sb), sx) && !ex_depends_on(ex_sym(sb), sq), "depends through names");
    Sym *from[2] = {sx, sy};
    Ex *to[2] = {y, ex_int(2)};
    SAME(ex_subst_n(ex_add(ex_mul(x, ex_int(3)), y), 2, from, to), ex_add(ex_mul(ex_int(3), y), ex_int(2)));
    /* D of the non-smooth functions; linearity refuses them */
    SAME(ex_diff(ex_fn1(FN_ABS, x), sx), ex_fn1(FN_SIGN, x));
    SAME(ex_diff(ex_fn1(FN_FLOOR, x), sx), ex_zero);
    CHECK(!ex_linear(ex_mul(ex_fn1(FN_SIGN, x), x), sx, &a, &b), "sign(x)*x is not linear in x");
    CHECK(!ex_linear(ex_fn1(FN_FLOOR, ex_mul(ex_int(3), x)), sx, &a, &b), "floor(3*x) is not linear in x");
    CHECK(ex_linear(ex_add(ex_sym(sa), L), sx, &a, &b) && a == y && b == L, "A + L is linear in x through A");
    /* the zero test looks inside products */
    CHECK(!expr_is_zero_numeric(ex_mul(ex_float(1e-12, NULL), x), 3), "1e-12*x is not zero");
    Ex *tz = ex_sub(ex_fn1(FN_TAN, q), ex_div(sq_, cq));
    CHECK(expr_is_zero_numeric(ex_mul(tz, ex_powi(L, 3)), 3), "(tan - sin/cos)*L^3 is zero");
    CHECK(expr_is_zero_numeric(ex_sub(ex_powi(ex_add(x, y), 3), ex_expand(ex_powi(ex_add(x, y), 3))), 3), "(x+y)^3 - expanded");
    CHECK(!expr_is_zero_numeric(ex_sub(ex_powi(ex_add(x, y), 3), ex_expand(ex_powi(ex_add(x, ex_mul(ex_float(1.000001, NULL), y)), 3))), 3), "a near miss is not zero");
    printf("sym: %d checks, %d failed\n", checks, fails);
    arena_free_all();
    return fails != 0;
}
