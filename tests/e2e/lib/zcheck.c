/* tests/e2e/lib/zcheck.c - checks the z-lines of a transcript (language.md 11.1 "Large
 * responses") by reading them back.
 *
 *   zcheck [-l LIMIT] Z.txt [PLAIN.txt]
 *
 * Z.txt is an --echo transcript.  Every line must have at most LIMIT characters (default
 * 20,000).  Each response `-> (n) NAME = VALUE` is evaluated: numbers, names, + - * / ^,
 * functions, vectors (a unit vector such as Nx> is a name), matrices [a, b;  c, d].  A name
 * z<digits> defined by a line must be new, and one used must have been defined before (else
 * the check fails) unless no line defines it (a name of the script); every other name has a
 * random value in [0.5, 1.5] (the same in both files), or the value of its last response.  With PLAIN.txt (the same script's transcript
 * without z's: MGC_LINE_LIMIT=1000000000) the responses other than z-lines must be the same
 * names with the same values, to 1e-9 of the magnitudes of their terms, at 3 random points.
 * Prints the counts; exit 0 when all holds, 1 otherwise, 2 on a usage or I/O error. */
#include <ctype.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct V { double v, s; } V;    /* a value and the magnitude of its terms */

/* ---- names ---- */

typedef struct Name { char *name; V v; int z, zline; } Name;   /* zline: a z-line defines it */
static Name *tab;
static size_t cap = 1 << 12, used;
static int trial;

static uint64_t hash_str(const char *s, size_t n)
{
    uint64_t h = 1469598103934665603ull;
    for (size_t i = 0; i < n; i++)
        h = (h ^ (unsigned char)s[i]) * 1099511628211ull;
    return h;
}

static Name *slot(const char *s, size_t n)
{
    for (size_t i = hash_str(s, n) & (cap - 1);; i = (i + 1) & (cap - 1))
        if (!tab[i].name || (strlen(tab[i].name) == n && !memcmp(tab[i].name, s, n)))
            return &tab[i];
}

static void define(const char *s, size_t n, V v, int z)
{
    Name *e = slot(s, n);
    if (!e->name) {
        e->name = malloc(n + 1);
        memcpy(e->name, s, n);
        e->name[n] = 0;
        if (2 * ++used > cap) {
            Name *old = tab;
            size_t oc = cap;
            cap *= 2;
            tab = calloc(cap, sizeof *tab);
            for (size_t i = 0; i < oc; i++)
                if (old[i].name)
                    *slot(old[i].name, strlen(old[i].name)) = old[i];
            free(old);
            e = slot(s, n);
        }
    }
    e->v = v;
    e->z = z;
}

static void clear(void)
{
    for (size_t i = 0; i < cap; i++)
        free(tab[i].name);
    memset(tab, 0, cap * sizeof *tab);
    used = 0;
}

static int is_z(const char *s, size_t n)
{
    if (n < 2 || s[0] != 'z')
        return 0;
    for (size_t i = 1; i < n; i++)
        if (!isdigit((unsigned char)s[i]))
            return 0;
    return 1;
}

/* ---- evaluation ---- */

typedef struct Rd { const char *s; const char *err; } Rd;

static V expr(Rd *r);

static V fail(Rd *r, const char *why)
{
    if (!r->err)
        r->err = why;
    return (V){NAN, NAN};
}

static int name_char(int c) { return isalnum(c) || c == '_' || c == '\''; }

static V call(Rd *r, const char *f, size_t n, V *a, int na)
{
    double x = a[0].v, s = a[0].s;
#define IS(name) (n == strlen(name) && !memcmp(f, name, n))
    if (IS("sqrt")) return (V){sqrt(x), sqrt(fabs(x)) + s / (2 * sqrt(fabs(x)) + 1e-300)};
    if (IS("sin")) return (V){sin(x), fabs(sin(x)) + s};
    if (IS("cos")) return (V){cos(x), fabs(cos(x)) + s};
    if (IS("tan")) return (V){tan(x), fabs(tan(x)) + s * (1 + tan(x) * tan(x))};
    if (IS("asin")) return (V){asin(x), fabs(asin(x)) + s / sqrt(fabs(1 - x * x) + 1e-300)};
    if (IS("acos")) return (V){acos(x), fabs(acos(x)) + s / sqrt(fabs(1 - x * x) + 1e-300)};
    if (IS("atan")) return (V){atan(x), fabs(atan(x)) + s};
    if (IS("sinh")) return (V){sinh(x), cosh(x) * (1 + s)};
    if (IS("cosh")) return (V){cosh(x), cosh(x) * (1 + s)};
    if (IS("tanh")) return (V){tanh(x), 1 + s};
    if (IS("exp")) return (V){exp(x), exp(x) * (1 + s)};
    if (IS("log")) return (V){log(x), fabs(log(x)) + s / fabs(x)};
    if (IS("log10")) return (V){log10(x), fabs(log10(x)) + s / fabs(x)};
    if (IS("abs")) return (V){fabs(x), s};
    if (IS("sign")) return (V){(double)((x > 0) - (x < 0)), 1};
    if (IS("floor")) return (V){floor(x), fabs(x) + 1};
    if (IS("ceil")) return (V){ceil(x), fabs(x) + 1};
    if (IS("round")) return (V){round(x), fabs(x) + 1};
    if (IS("int")) return (V){trunc(x), fabs(x) + 1};
    if (IS("atan2") && na == 2) return (V){atan2(x, a[1].v), fabs(atan2(x, a[1].v)) + (s + a[1].s) / (hypot(x, a[1].v) + 1e-300)};
    if (IS("min") || IS("max")) {
        V m = a[0];
        for (int i = 1; i < na; i++)
            if (IS("min") ? a[i].v < m.v : a[i].v > m.v)
                m = a[i];
        for (int i = 0; i < na; i++)
            if (a[i].s > m.s)
                m.s = a[i].s;
        return m;
    }
#undef IS
    return fail(r, "unknown function");
}

static V primary(Rd *r)
{
    const char *s = r->s;
    if (*s == '(') {
        r->s++;
        V v = expr(r);
        if (*r->s != ')')
            return fail(r, "')' expected");
        r->s++;
        return v;
    }
    if (isdigit((unsigned char)*s) || *s == '.') {
        char *end;
        double v = strtod(s, &end);
        r->s = end;
        while (*r->s == '>')            /* 0>, 0>> */
            r->s++;
        return (V){v, fabs(v)};
    }
    if (isalpha((unsigned char)*s) || *s == '_') {
        const char *b = s;
        while (name_char((unsigned char)*s))
            s++;
        size_t n = (size_t)(s - b);
        if (*s == '(') {
            int na = 0, acap = 8;
            V *a = malloc((size_t)acap * sizeof *a);
            r->s = s + 1;
            for (;;) {
                if (na == acap)
                    a = realloc(a, (size_t)(acap *= 2) * sizeof *a);
                a[na++] = expr(r);
                if (*r->s != ',')
                    break;
                r->s++;
            }
            if (*r->s != ')') {
                free(a);
                return fail(r, "')' expected after arguments");
            }
            r->s++;
            V v = call(r, b, n, a, na);
            free(a);
            return v;
        }
        while (*s == '>')               /* a unit vector: Nx>, a dyadic's Nx>*Ny> */
            s++;
        if (*s == '[') {                /* Kane[1] */
            while (*s && *s != ']')
                s++;
            if (*s == ']')
                s++;
        }
        n = (size_t)(s - b);
        r->s = s;
        Name *e = slot(b, n);
        if (e->name && !(e->zline && !e->z))
            return e->v;
        if (e->name && e->zline)
            return fail(r, "a z used before its definition");
        double v = 0.5 + (double)(hash_str(b, n) * (uint64_t)(2 * trial + 1) >> 11) / 9007199254740992.0;
        define(b, n, (V){v, v}, 0);
        return (V){v, v};
    }
    if (*s == '?')
        return r->s++, (V){NAN, NAN};
    return fail(r, "unexpected character");
}

static V unary(Rd *r);

static V power(Rd *r)
{
    V b = primary(r);
    if (*r->s != '^')
        return b;
    r->s++;
    V e = unary(r);
    double v = pow(b.v, e.v);
    return (V){v, fabs(v) * (1 + fabs(e.v) * b.s / (fabs(b.v) + 1e-300) + e.s * fabs(log(fabs(b.v) + 1e-300)))};
}

static V unary(Rd *r)
{
    if (*r->s == '-') {
        r->s++;
        V v = unary(r);
        return (V){-v.v, v.s};
    }
    return power(r);
}

static V term(Rd *r)
{
    V v = unary(r);
    while (*r->s == '*' || *r->s == '/') {
        char op = *r->s++;
        V w = unary(r);
        if (op == '*')
            v = (V){v.v * w.v, v.s * w.s};
        else
            v = (V){v.v / w.v, v.s / fabs(w.v) + fabs(v.v) * w.s / (w.v * w.v)};
    }
    return v;
}

static V expr(Rd *r)
{
    V v = term(r);
    for (;;) {
        if (r->s[0] == ' ' && (r->s[1] == '+' || r->s[1] == '-') && r->s[2] == ' ')
            r->s++;
        if (*r->s != '+' && *r->s != '-')
            return v;
        char op = *r->s++;
        if (*r->s == ' ')
            r->s++;
        V w = term(r);
        v = (V){op == '+' ? v.v + w.v : v.v - w.v, v.s + w.s};
    }
}

/* a value: an expression, or a matrix [a, b;  c, d] */
static int value(Rd *r, V *out, int max)
{
    int n = 0;
    if (*r->s != '[') {
        out[n++] = expr(r);
        return n;
    }
    r->s++;
    for (;;) {
        V v = expr(r);
        if (n < max)
            out[n++] = v;
        if (r->s[0] == ',' && r->s[1] == ' ')
            r->s += 2;
        else if (r->s[0] == ';' && r->s[1] == ' ' && r->s[2] == ' ')
            r->s += 3;
        else
            break;
    }
    if (*r->s != ']')
        fail(r, "']' expected");
    else
        r->s++;
    return n;
}

/* ---- transcripts ---- */

typedef struct Resp { char *name; V v[64]; int n; } Resp;
typedef struct Run { Resp *r; int n, cap; long lines, zs, bytes, longest; int bad; } Run;

static int read_file(const char *path, Run *run, long limit)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        perror(path);
        return 2;
    }
    char *line = NULL;
    size_t lcap = 0;
    ssize_t len;
    clear();
    while ((len = getline(&line, &lcap, f)) >= 0) {     /* the names z-lines define */
        char *p = strncmp(line, "-> (", 4) ? NULL : strchr(line, ')');
        if (!p || p[1] != ' ')
            continue;
        char *name = p + 2, *eq = strstr(name, " = ");
        if (eq && is_z(name, (size_t)(eq - name))) {
            define(name, (size_t)(eq - name), (V){NAN, NAN}, 0);
            slot(name, (size_t)(eq - name))->zline = 1;
        }
    }
    rewind(f);
    while ((len = getline(&line, &lcap, f)) >= 0) {
        if (len && line[len - 1] == '\n')
            line[--len] = 0;
        run->lines++;
        run->bytes += len + 1;
        if (len > run->longest)
            run->longest = len;
        if (limit && len > limit && run->bad < 10) {
            printf("%s:%ld: a line of %ld characters (more than %ld)\n", path, run->lines, (long)len, limit);
            run->bad++;
        }
        if (strncmp(line, "-> (", 4))
            continue;
        char *p = strchr(line, ')');
        if (!p || p[1] != ' ')
            continue;
        char *name = p + 2, *eq = strstr(name, " = ");
        if (!eq)
            continue;
        size_t nl = (size_t)(eq - name);
        Rd r = {eq + 3, NULL};
        V v[64];
        int nv = value(&r, v, 64);
        if (!r.err && *r.s)
            r.err = "text after the value";
        if (r.err) {
            printf("%s:%ld: %.*s: %s at '%.40s'\n", path, run->lines, (int)nl, name, r.err, r.s);
            run->bad++;
            continue;
        }
        if (is_z(name, nl)) {
            Name *e = slot(name, nl);
            if (e->name && e->z) {
                printf("%s:%ld: %.*s defined twice\n", path, run->lines, (int)nl, name);
                run->bad++;
            }
            define(name, nl, v[0], 1);
            slot(name, nl)->zline = 1;
            run->zs++;
            continue;
        }
        size_t k = 0;
        while (k < nl && name_char((unsigned char)name[k]))
            k++;
        if (k == nl && nv == 1)
            define(name, nl, v[0], 0);
        if (run->n == run->cap)
            run->r = realloc(run->r, (size_t)(run->cap = 2 * run->cap + 16) * sizeof *run->r);
        Resp *q = &run->r[run->n++];
        q->name = strndup(name, nl);
        q->n = nv;
        memcpy(q->v, v, (size_t)nv * sizeof *v);
    }
    free(line);
    fclose(f);
    return 0;
}

static void run_free(Run *r)
{
    for (int i = 0; i < r->n; i++)
        free(r->r[i].name);
    free(r->r);
}

int main(int argc, char **argv)
{
    long limit = 20000;
    int a = 1;
    if (a + 1 < argc && !strcmp(argv[a], "-l")) {
        limit = atol(argv[a + 1]);
        a += 2;
    }
    if (argc - a < 1 || argc - a > 2) {
        fprintf(stderr, "usage: zcheck [-l LIMIT] Z.txt [PLAIN.txt]\n");
        return 2;
    }
    tab = calloc(cap, sizeof *tab);
    int bad = 0;
    long compared = 0;
    for (trial = 0; trial < 3; trial++) {
        Run z = {0}, p = {0};
        if (read_file(argv[a], &z, limit))
            return 2;
        bad += z.bad;
        if (trial == 0)
            printf("zcheck: %s: %ld lines, %ld z's, %d other responses, %ld characters, longest line %ld\n", argv[a],
                   z.lines, z.zs, z.n, z.bytes, z.longest);
        if (argc - a == 2) {
            if (read_file(argv[a + 1], &p, 0))
                return 2;
            bad += p.bad;
            if (trial == 0)
                printf("zcheck: %s: %ld lines, %d responses, %ld characters, longest line %ld\n", argv[a + 1],
                       p.lines, p.n, p.bytes, p.longest);
            if (p.n != z.n) {
                printf("zcheck: %d responses against %d\n", z.n, p.n);
                bad++;
            }
            for (int i = 0; i < z.n && i < p.n; i++) {
                Resp *x = &z.r[i], *y = &p.r[i];
                if (strcmp(x->name, y->name) || x->n != y->n) {
                    printf("zcheck: response %d is %s (%d values) against %s (%d)\n", i + 1, x->name, x->n, y->name, y->n);
                    bad++;
                    continue;
                }
                for (int k = 0; k < x->n; k++) {
                    double u = x->v[k].v, w = y->v[k].v, s = x->v[k].s + y->v[k].s;
                    compared++;
                    if (isnan(u) && isnan(w))
                        continue;
                    if (!(fabs(u - w) <= 1e-9 * s + 1e-300)) {
                        printf("zcheck: %s [%d]: %.17g against %.17g (terms %.3g)\n", x->name, k + 1, u, w, s);
                        bad++;
                    }
                }
            }
        }
        run_free(&z);
        run_free(&p);
        if (bad)
            break;
    }
    if (argc - a == 2)
        printf("zcheck: %ld values compared at 3 points\n", compared);
    clear();
    free(tab);
    return bad ? 1 : 0;
}
