/* tests/unit/test_sym.c - canonical form, exact arithmetic, D and Dt. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "expr.h"

static int fails, checks;

#define CHECK(cond, ...) do { checks++; if (!(cond)) { fails++; printf("FAIL %s:%d: ", __FILE__, __LINE__); printf(__VA_ARGS__); printf("\n"); } } while (0)
#define SAME(a, b) CHECK((a) == (b), "%s  !=  %s", ex_to_text(a), ex_to_text(b))
#define TEXT(e, s) CHECK(strcmp(ex_to_text(e), s) == 0, "text '%s', expected '%s'", ex_to_text(e), s)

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
    printf("sym: %d checks, %d failed\n", checks, fails);
    arena_free_all();
    return fails != 0;
}
