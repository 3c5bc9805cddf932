/* tests/unit/test_three_ways.c - the same system by F = m a, Kane and Lagrange
 * gives the same functions: each state's rate, evaluated at 100 random states
 * (and random constants), agrees between the formulations to 1e-12 relative.
 * (acceptance-orbit.md 1.7-1.8: "r'' and theta'' are the same function".) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ast.h"
#include "eval.h"

static int fails;

static Model *load(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        printf("cannot open %s\n", path);
        exit(2);
    }
    static char bufs[8][1 << 16];
    static int k;
    char *buf = bufs[k++ % 8];
    size_t n = fread(buf, 1, (1 << 16) - 2, f);
    fclose(f);
    if (!n || buf[n - 1] != '\n')
        buf[n++] = '\n';
    buf[n] = 0;
    diag_init(path, buf, n);
    Program *p = parse_file(path, buf, n);
    EvalOptions opt = {.path = path, .base = "t", .units = UNITS_ERROR, .eom = EOM_AUTO};
    EvalResult r = eval_program(p, &opt);
    if (r.errors || !r.model) {
        printf("%s: %d errors, model %p\n", path, r.errors, (void *)r.model);
        exit(1);
    }
    return r.model;
}

/* a value per symbol name (case-insensitive), the same in every model */
static int trial;
static double value_of(Sym *s, void *ctx)
{
    (void)ctx;
    if (s->kind == SYM_T)
        return 0.37 + trial * 0.01;
    unsigned long h = 5381;
    for (const char *p = s->name; *p; p++)
        h = h * 33 + (unsigned char)(*p >= 'A' && *p <= 'Z' ? *p + 32 : *p);
    h ^= (unsigned long)trial * 2654435761u;
    h = (h ^ (h >> 13)) * 0x5bd1e995u;
    return 0.5 + (double)((h >> 8) % 100000) / 100000.0;
}

static void compare(const char *a, const char *b)
{
    char pa[512], pb[512];
    snprintf(pa, sizeof pa, "%s/inputs/%s.mg", getenv("MGC_TOP"), a);
    snprintf(pb, sizeof pb, "%s/inputs/%s.mg", getenv("MGC_TOP"), b);
    Model *x = load(pa), *y = load(pb);
    if (x->nstate != y->nstate) {
        printf("FAIL %s has %d states, %s %d\n", a, x->nstate, b, y->nstate);
        fails++;
        return;
    }
    double worst = 0;
    for (int i = 0; i < x->nstate; i++) {
        if (strcmp(x->states[i].sym->name, y->states[i].sym->name) != 0) {
            printf("FAIL state %d is %s in %s but %s in %s\n", i, x->states[i].sym->name, a, y->states[i].sym->name, b);
            fails++;
            return;
        }
        for (trial = 0; trial < 100; trial++) {
            double u = ex_eval(x->states[i].rate, value_of, NULL);
            double v = ex_eval(y->states[i].rate, value_of, NULL);
            double d = fabs(u - v) / (1e-300 + fmax(fabs(u), fabs(v)));
            if (!(d <= 1e-12) && fabs(u - v) > 1e-300) {
                printf("FAIL %s vs %s: rate of %s differs at trial %d: %.17g vs %.17g\n", a, b, x->states[i].sym->name, trial, u, v);
                fails++;
                break;
            }
            if (d > worst && fabs(u - v) > 1e-300)
                worst = d;
        }
    }
    printf("%s vs %s: %d rates equal at 100 random states (largest relative difference %.2e)\n", a, b, x->nstate, worst);
}

int main(void)
{
    if (!getenv("MGC_TOP")) {
        printf("MGC_TOP is not set\n");
        return 2;
    }
    compare("orbit", "orbit_kane");
    compare("orbit", "orbit_lagrange");
    compare("quake_fma", "quake_kane");
    compare("quake_fma", "quake_lagrange");
    compare("double_pendulum_kane", "double_pendulum_lagrange");
    return fails != 0;
}
