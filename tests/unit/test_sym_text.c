/* tests/unit/test_sym_text.c - the MotionGenesis text printer, round trip:
 * random expressions are printed with ex_to_text, read back by mgc (the real
 * parser and evaluator) in a script `eK = TEXT` / `vK = EvaluateToNumber(eK)`,
 * and the value mgc prints (7 significant digits) must be ex_eval's.  Catches
 * precedence and sign mistakes in the printer.  Needs $MGC (tests/run.sh sets
 * it); skipped (exit 77) without it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "expr.h"

enum { N = 400 };

static uint64_t rng = 0x853c49e6748fea9bull;
static int pick(int n)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (int)(rng % (uint64_t)n);
}

static Sym *sx, *sy, *sz;
static double value(Sym *s, void *ctx)
{
    (void)ctx;
    return s == sx ? 0.7 : s == sy ? -0.4 : 1.1;
}

static Ex *positive(Ex *a) { return ex_add(ex_rat(3, 2), ex_powi(a, 2)); }

static Ex *gen(int depth)
{
    if (depth == 0) {
        switch (pick(9)) {
        case 0: return ex_rat(pick(9) - 4, 1 + pick(4));
        case 1: return ex_float(0.25, "0.25");
        case 2: return ex_sym(sym_pi());
        case 3: case 4: return ex_sym(sx);
        case 5: case 6: return ex_sym(sy);
        default: return ex_sym(sz);
        }
    }
    Ex *a = gen(depth - 1), *b = gen(depth - 1);
    static const int64_t rp[] = {1, -1, 3, 2, -5}, rq[] = {2, 2, 2, 3, 4};
    int r;
    switch (pick(16)) {
    case 0: return ex_add(a, b);
    case 1: return ex_sub(a, b);
    case 2: return ex_mul(a, b);
    case 3: return ex_div(a, positive(b));
    case 4: return ex_powi(a, 2 + pick(2));
    case 5: return ex_powi(positive(a), -1 - pick(3));
    case 6: r = pick(5); return ex_pow(positive(a), ex_rat(rp[r], rq[r]));
    case 7: return ex_pow(positive(a), ex_fn1(FN_TANH, b));
    case 8: return ex_fn1(FN_SIN, a);
    case 9: return ex_fn1(FN_COS, ex_sub(a, b));
    case 10: { Ex *v[2] = {a, positive(b)}; return ex_fn(FN_ATAN2, 2, v); }
    case 11: return ex_neg(ex_mul(a, b));
    case 12: return ex_fn1(FN_EXP, ex_fn1(FN_TANH, a));
    case 13: return ex_fn1(FN_LOG, positive(a));
    case 14: return ex_mul(ex_rat(pick(9) - 4, 1 + pick(5)), a);
    default: return ex_pow(ex_int(2 + pick(3)), ex_rat(1, 2 + pick(2)));
    }
}

int main(void)
{
    const char *mgc = getenv("MGC");
    if (!mgc) {
        printf("MGC is not set (run through tests/run.sh)\n");
        return 77;
    }
    ex_init();
    sx = sym_new("x", SYM_CONST, 0, NULL);
    sy = sym_new("y", SYM_CONST, 0, NULL);
    sz = sym_new("z", SYM_CONST, 0, NULL);
    Ex *e[N];
    FILE *f = fopen("text.mg", "w");
    if (!f)
        return 1;
    fprintf(f, "Constant x = 0.7, y = -0.4, z = 1.1\n");
    for (int i = 0; i < N; i++) {
        e[i] = gen(1 + pick(3));
        fprintf(f, "e%d = %s\nv%d = EvaluateToNumber(e%d)\n", i, ex_to_text(e[i]), i, i);
    }
    fclose(f);
    char cmd[1024];
    snprintf(cmd, sizeof cmd, "'%s' --echo --no-build --units=off text.mg > text.out 2> text.err", mgc);
    int rc = system(cmd);
    if (rc != 0) {
        printf("FAIL: mgc exit status %d on the printed text (text.err):\n", rc);
        system("head -20 text.err");
        return 1;
    }
    FILE *in = fopen("text.out", "r");
    if (!in)
        return 1;
    int fails = 0, seen = 0;
    char line[65536];
    while (fgets(line, sizeof line, in)) {
        int n, k;
        double v;
        char *p = strstr(line, "-> (");
        if (!p || sscanf(p, "-> (%d) v%d = %lf", &n, &k, &v) != 3 || k < 0 || k >= N)
            continue;
        seen++;
        double want = ex_eval(e[k], value, NULL);
        if (!(fabs(v - want) <= 1e-5 * (1 + fabs(want)))) {
            if (fails++ < 10)
                printf("FAIL: %s\n     reads back as %.7g, ex_eval gives %.10g\n", ex_to_text(e[k]), v, want);
        }
    }
    fclose(in);
    if (seen != N) {
        printf("FAIL: %d of %d values read back\n", seen, N);
        fails++;
    }
    printf("sym text: %d expressions printed, read back by mgc and evaluated; %d failed\n", N, fails);
    arena_free_all();
    return fails != 0;
}
