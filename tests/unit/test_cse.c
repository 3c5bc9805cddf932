/* tests/unit/test_cse.c - common-subexpression elimination (codegen/cse.c):
 * shared nodes are emitted once, every local is used at least twice, locals
 * come before their first use, names keep their own identifiers, the output is
 * the same on a second run, and the C (compiled with -Wall -Wextra -Werror,
 * so an unused local fails) computes what ex_eval computes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cse.h"
#include "expr.h"

static int fails, checks;
#define CHECK(cond, ...) do { checks++; if (!(cond)) { fails++; printf("FAIL %s:%d: ", __FILE__, __LINE__); printf(__VA_ARGS__); printf("\n"); } } while (0)

static const char *cname(Sym *s, void *ctx)
{
    (void)ctx;
    return s->kind == SYM_PI ? "MG_PI" : s->name;
}

/* the plain prints see the names as KE_, PE_ (the block with the locals defines KE, PE) */
static const char *cname_(Sym *s, void *ctx)
{
    (void)ctx;
    if (s->kind == SYM_NAME)
        return arena_printf("%s_", s->name);
    return s->kind == SYM_PI ? "MG_PI" : s->name;
}

static double value(Sym *s, void *ctx)
{
    (void)ctx;
    return 0.3 + 0.1 * s->id;
}

static uint64_t rng = 88172645463325252ull;
static int pick(int n)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (int)(rng % (uint64_t)n);
}

enum { NROOT = 300, NSHARED = 12 };

/* roots built from a pool of shared subexpressions */
static Ex *shared[NSHARED];
static Ex *leaves[6];

static Ex *positive(Ex *a) { return ex_add(ex_rat(3, 2), ex_powi(a, 2)); }

static Ex *gen(int depth)
{
    if (depth == 0) {
        switch (pick(8)) {
        case 0: return ex_rat(pick(7) - 3, 1 + pick(4));
        case 1: return ex_float(0.25, "0.25");
        case 2: case 3: return leaves[pick(6)];
        default: return shared[pick(NSHARED)];
        }
    }
    Ex *a = gen(depth - 1), *b = gen(depth - 1);
    static const int64_t rp[] = {1, -1, 3, 2, -5}, rq[] = {2, 2, 2, 3, 4};
    int r;
    switch (pick(14)) {
    case 0: return ex_add(a, b);
    case 1: return ex_mul(a, b);
    case 2: return ex_div(a, ex_add(ex_int(2), ex_powi(b, 2)));
    case 3: return ex_fn1(FN_SIN, ex_add(a, b));
    case 4: return ex_powi(ex_add(a, ex_int(1)), 2 + pick(2));
    case 5: return ex_sub(ex_mul(ex_int(3), a), b);
    case 6: return ex_mul(ex_rat(pick(9) - 4, 1 + pick(5)), ex_div(a, positive(b)));
    case 7: return ex_powi(positive(a), -1 - pick(5));
    case 8: r = pick(5); return ex_mul(b, ex_pow(positive(a), ex_rat(rp[r], rq[r])));
    case 9: return ex_pow(positive(a), ex_fn1(FN_TANH, b));
    case 10: { Ex *v[2] = {a, positive(b)}; return ex_fn(FN_ATAN2, 2, v); }
    case 11: return ex_neg(ex_mul(a, ex_powi(positive(b), -2)));
    case 12: return ex_fn1(FN_TAN, ex_fn1(FN_TANH, a));
    default: return ex_sub(ex_div(ex_int(1), positive(a)), ex_mul(ex_rat(1, 3), b));
    }
}

/* each local as the C emitter writes it */
static const char *local(void *ctx, FILE *f, const char *indent, int k, const char *text)
{
    (void)ctx;
    char *id = arena_printf("mg_z%d", k + 1);
    fprintf(f, "%sconst double %s = %s;\n", indent, id, text);
    return id;
}

/* the function body for the roots and the names, as cg_emit writes it */
static char *emit(Ex **roots, int n, Sym **names, int nnames)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    Cse *cs = cse_new(ex_lang(LANG_C), cname, NULL, local, NULL);
    for (int i = 0; i < nnames; i++)
        cse_use(cs, names[i]->def);
    for (int i = 0; i < n; i++)
        cse_use(cs, roots[i]);
    for (int i = 0; i < nnames; i++) {
        const char *t = cse_def(cs, f, "    ", names[i]->def, names[i]->name);
        fprintf(f, "    /* the name %s */\n    const double %s = %s;\n", names[i]->name, names[i]->name, t);
    }
    for (int i = 0; i < n; i++) {
        const char *t = cse_expr(cs, f, "    ", roots[i]);
        fprintf(f, "    out[%d] = %s;\n", i, t);
    }
    cse_free(cs);
    fclose(f);
    return buf;
}

static int occurrences(const char *text, const char *id)
{
    int k = 0;
    size_t n = strlen(id);
    for (const char *p = text; (p = strstr(p, id)); p += n)
        if (!(p[n] >= '0' && p[n] <= '9') && !(p[n] >= 'a' && p[n] <= 'z') && p[n] != '_')
            k++;
    return k;
}

int main(void)
{
    ex_init();
    const char *ln[6] = {"a", "b", "q", "r", "s", "w"};
    Sym *ls[6];
    for (int i = 0; i < 6; i++) {
        ls[i] = sym_new(ln[i], SYM_CONST, 0, NULL);
        leaves[i] = ex_sym(ls[i]);
    }
    for (int i = 0; i < NSHARED; i++) {
        Ex *x = leaves[i % 6], *y = leaves[(i * 5 + 1) % 6];
        switch (i % 4) {
        case 0: shared[i] = ex_fn1(FN_COS, ex_mul(x, y)); break;
        case 1: shared[i] = ex_add(ex_powi(x, 2), y); break;
        case 2: shared[i] = ex_pow(ex_add(ex_int(1), ex_powi(y, 2)), ex_rat(1, 2)); break;
        default: shared[i] = ex_fn1(FN_EXP, ex_neg(x)); break;
        }
    }
    /* two names: one defined by a shared node, one using the first */
    Sym *n1 = sym_new("KE", SYM_NAME, 0, NULL), *n2 = sym_new("PE", SYM_NAME, 0, NULL);
    n1->def = ex_mul(shared[0], ex_add(shared[1], shared[2]));
    n2->def = ex_add(ex_mul(ex_sym(n1), shared[1]), shared[0]);
    ex_defs_changed();
    Sym *names[2] = {n1, n2};
    Ex *roots[NROOT];
    for (int i = 0; i < NROOT; i++)
        roots[i] = gen(1 + pick(3));
    roots[3] = ex_sym(n2);
    roots[7] = n1->def;                     /* the very node of a name's definition */
    roots[8] = roots[9];                    /* the same expression twice */

    char *body = emit(roots, NROOT, names, 2);
    char *again = emit(roots, NROOT, names, 2);
    CHECK(strcmp(body, again) == 0, "the output is not reproducible");
    /* every local used at least twice, defined before its first use, defined once */
    int nloc = 0;
    for (int k = 1;; k++) {
        char id[32], def[48];
        snprintf(id, sizeof id, "mg_z%d", k);
        snprintf(def, sizeof def, "const double %s =", id);
        const char *d = strstr(body, def);
        if (!d)
            break;
        nloc++;
        CHECK(occurrences(body, id) >= 3, "%s is used %d times", id, occurrences(body, id) - 1);
        const char *first = strstr(body, id);
        CHECK(first == d + strlen("const double "), "%s used before it is defined", id);
    }
    CHECK(nloc > 0, "no common subexpressions found");
    CHECK(strstr(body, "const double KE = ") && strstr(body, "const double PE = "), "the names keep their identifiers");
    CHECK(strstr(body, "out[7] = KE;"), "a root equal to a name's definition uses the name");
    /* cos(a*q) etc. appear once, as their local */
    char *c0 = ex_to_c(shared[0], cname, NULL);
    CHECK(occurrences(body, c0) <= 1, "%s printed %d times", c0, occurrences(body, c0));

    /* compile it and compare with ex_eval */
    FILE *f = fopen("cse_check.c", "w");
    if (!f) {
        printf("cannot write cse_check.c\n");
        return 1;
    }
    fprintf(f, "#include <math.h>\n#include <stdio.h>\n#define MG_PI 3.14159265358979323846\nint main(void)\n{\n");
    for (int i = 0; i < 6; i++)
        fprintf(f, "    const double %s = %.17g;\n", ln[i], value(ls[i], NULL));
    fprintf(f, "    double out[%d], plain[%d];\n", NROOT, NROOT);
    for (int i = 0; i < 2; i++)                 /* the names, for the plain prints */
        fprintf(f, "    const double %s_ = %s;\n", names[i]->name, ex_to_c(names[i]->def, cname_, NULL));
    for (int i = 0; i < NROOT; i++)
        fprintf(f, "    plain[%d] = %s;\n", i, ex_to_c(roots[i], cname_, NULL));
    fprintf(f, "    {\n%s    }\n", body);
    fprintf(f, "    for (int i = 0; i < %d; i++)\n        printf(\"%%.17g %%.17g\\n\", out[i], plain[i]);\n"
               "    return 0;\n}\n", NROOT);
    fclose(f);
    const char *cc = getenv("CC") ? getenv("CC") : "cc";
    char cmd[512];
    snprintf(cmd, sizeof cmd, "%s -std=c11 -Wall -Wextra -Werror -o cse_check cse_check.c -lm && ./cse_check > cse_check.out", cc);
    int rc = system(cmd);
    CHECK(rc == 0, "the C did not compile warning-free or did not run:\n%s", body);
    FILE *in = rc == 0 ? fopen("cse_check.out", "r") : NULL;
    for (int i = 0; in && i < NROOT; i++) {
        double got, plain, want = ex_eval(roots[i], value, NULL);
        if (fscanf(in, "%lf %lf", &got, &plain) != 2) {
            CHECK(0, "missing output %d", i);
            break;
        }
        CHECK(fabs(got - want) <= 1e-12 * (1 + fabs(want)), "out[%d] = %.17g, ex_eval %.17g", i, got, want);
        CHECK(fabs(plain - want) <= 1e-12 * (1 + fabs(want)), "plain C of root %d = %.17g, ex_eval %.17g: %s", i, plain,
              want, ex_to_c(roots[i], cname, NULL));
    }
    if (in)
        fclose(in);
    printf("cse: %d roots, %d locals, %d checks, %d failed\n", NROOT, nloc, checks, fails);
    free(body);
    free(again);
    arena_free_all();
    return fails != 0;
}
