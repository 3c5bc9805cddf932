/* tests/unit/test_zprint.c - the transcript's named subexpressions (sym/zprint.c,
 * language.md 11.1 "Large responses").
 *
 * Every response is printed through zp_respond into a little transcript; each z-line and
 * response line is then read back by an evaluator of the MotionGenesis text written here
 * (numbers, names, + - * / ^, functions), so that a z used before its definition, a line
 * longer than the limit, or a response whose z's do not add up to the expression (compared
 * with ex_eval at random values, to 1e-12 relative) fails the test.  The figures printed
 * (time, lines, characters) are not checked: no timed tests. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "expr.h"
#include "zprint.h"

static int fails, checks;
#define CHECK(cond, ...) do { checks++; if (!(cond)) { fails++; printf("FAIL %s:%d: ", __FILE__, __LINE__); printf(__VA_ARGS__); printf("\n"); } } while (0)

/* ---- a transcript: the lines zp_respond prints ---- */

typedef struct Line { char *name, *text; int n; } Line;
static Line *lines;
static int nlines, caplines, counter;
static size_t longest, total;

static void emit(void *ctx, const char *name, const char *text)
{
    (void)ctx;
    if (nlines == caplines) {
        caplines = caplines ? 2 * caplines : 64;
        lines = realloc(lines, (size_t)caplines * sizeof *lines);
    }
    size_t len = (size_t)snprintf(NULL, 0, "-> (%d) %s = %s", ++counter, name, text);
    if (len > longest)
        longest = len;
    total += len + 1;
    lines[nlines++] = (Line){strdup(name), strdup(text), counter};
}

static void clear_z(void);

/* a new transcript: no lines, no z's */
static void clear_lines(void)
{
    for (int i = 0; i < nlines; i++)
        free(lines[i].name), free(lines[i].text);
    nlines = 0;
    counter = 0;
    clear_z();
}

/* ---- the values of names: the symbols' (random) and the z's as read ---- */

typedef struct Named { char *name; double v; } Named;
static Named *vals;                 /* open addressing by name */
static size_t capvals = 1 << 16, nvals;

static size_t name_hash(const char *s)
{
    size_t h = 1469598103934665603ull;
    while (*s)
        h = (h ^ (unsigned char)*s++) * 1099511628211ull;
    return h;
}

static Named *slot(const char *name)
{
    if (!vals)
        vals = calloc(capvals, sizeof *vals);
    for (size_t i = name_hash(name) & (capvals - 1);; i = (i + 1) & (capvals - 1))
        if (!vals[i].name || !strcmp(vals[i].name, name))
            return &vals[i];
}

static int lookup(const char *name, double *v)
{
    Named *n = slot(name);
    if (!n->name)
        return 0;
    *v = n->v;
    return 1;
}

static void set_val(const char *name, double v)
{
    Named *n = slot(name);
    if (!n->name) {
        n->name = strdup(name);
        nvals++;
    }
    n->v = v;
    if (2 * nvals > capvals) {          /* grow */
        Named *old = vals;
        size_t oc = capvals;
        capvals *= 2;
        vals = calloc(capvals, sizeof *vals);
        for (size_t i = 0; i < oc; i++)
            if (old[i].name)
                *slot(old[i].name) = old[i];
        free(old);
    }
}

static void clear_z(void)
{
    Named *old = vals;
    vals = calloc(capvals, sizeof *vals);
    nvals = 0;
    for (size_t i = 0; old && i < capvals; i++) {
        if (!old[i].name)
            continue;
        if (old[i].name[0] == 'z' && old[i].name[1] >= '0' && old[i].name[1] <= '9')
            free(old[i].name);
        else {
            *slot(old[i].name) = old[i];
            nvals++;
        }
    }
    free(old);
}

static double sym_value(Sym *s, void *ctx)
{
    (void)ctx;
    double v;
    return lookup(s->name, &v) ? v : NAN;
}

/* ---- reading the text back ---- */

typedef struct Rd { const char *s; int bad; char why[160]; } Rd;

static double rd_expr(Rd *r);

static void rd_fail(Rd *r, const char *why)
{
    if (!r->bad)
        snprintf(r->why, sizeof r->why, "%s at '%.30s'", why, r->s);
    r->bad = 1;
}

static double rd_primary(Rd *r)
{
    const char *s = r->s;
    if (*s == '(') {
        r->s++;
        double v = rd_expr(r);
        if (*r->s != ')')
            rd_fail(r, "')' expected");
        else
            r->s++;
        return v;
    }
    if ((*s >= '0' && *s <= '9') || *s == '.') {
        char *end;
        double v = strtod(s, &end);
        r->s = end;
        return v;
    }
    if ((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || *s == '_') {
        char name[64];
        int k = 0;
        while (((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z') || (*s >= '0' && *s <= '9') || *s == '_' ||
                *s == '\'') && k < 63)
            name[k++] = *s++;
        name[k] = 0;
        r->s = s;
        if (*s == '(') {
            double *a = NULL;
            int n = 0, cap = 0;
            r->s++;
            for (;;) {
                if (n == cap)
                    a = realloc(a, (size_t)(cap = 2 * cap + 4) * sizeof *a);
                a[n++] = rd_expr(r);
                if (*r->s == ',') {
                    r->s++;
                    continue;
                }
                break;
            }
            if (*r->s != ')')
                rd_fail(r, "')' expected after arguments");
            else
                r->s++;
            int fn = fn_lookup(name);
            double v = !strcmp(name, "sqrt") ? sqrt(a[0]) : fn >= 0 ? fn_apply((FnId)fn, n, a) : NAN;
            if (fn < 0 && strcmp(name, "sqrt"))
                rd_fail(r, "unknown function");
            free(a);
            return v;
        }
        double v;
        if (!lookup(name, &v)) {
            rd_fail(r, "a name used before its definition");
            return NAN;
        }
        return v;
    }
    rd_fail(r, "unexpected character");
    return NAN;
}

static double rd_unary(Rd *r);

static double rd_power(Rd *r)
{
    double b = rd_primary(r);
    if (*r->s == '^') {
        r->s++;
        return pow(b, rd_unary(r));
    }
    return b;
}

static double rd_unary(Rd *r)
{
    if (*r->s == '-') {
        r->s++;
        return -rd_unary(r);
    }
    return rd_power(r);
}

static double rd_term(Rd *r)
{
    double v = rd_unary(r);
    while (*r->s == '*' || *r->s == '/') {
        char op = *r->s++;
        double w = rd_unary(r);
        v = op == '*' ? v * w : v / w;
    }
    return v;
}

static void skip_blank_op(Rd *r)
{
    if (r->s[0] == ' ' && (r->s[1] == '+' || r->s[1] == '-') && r->s[2] == ' ')
        r->s++;             /* " + " between the terms of a whole value */
}

static double rd_expr(Rd *r)
{
    double v = rd_term(r);
    for (;;) {
        skip_blank_op(r);
        if (*r->s != '+' && *r->s != '-')
            return v;
        char op = *r->s++;
        if (*r->s == ' ')
            r->s++;
        double w = rd_term(r);
        v = op == '+' ? v + w : v - w;
    }
}

/* Reads lines [from, nlines): each z-line defines its z (which must be new), the last line is
 * the response, whose value is returned.  *ok = 0 (with a message) on a malformed line. */
static double read_back(int from, int *ok)
{
    double v = NAN;
    *ok = 1;
    for (int i = from; i < nlines; i++) {
        Rd r = {lines[i].text, 0, ""};
        v = rd_expr(&r);
        if (!r.bad && *r.s)
            rd_fail(&r, "text after the value");
        if (r.bad) {
            printf("     line (%d) %s: %s\n", lines[i].n, lines[i].name, r.why);
            *ok = 0;
            return NAN;
        }
        if (i < nlines - 1) {
            double old;
            if (lookup(lines[i].name, &old)) {
                printf("     %s defined twice\n", lines[i].name);
                *ok = 0;
            }
            set_val(lines[i].name, v);
        }
    }
    return v;
}

static int close_to(double a, double b) { return fabs(a - b) <= 1e-12 * (1 + fabs(b)); }

/* prints e as response `name` and checks it; returns the number of z-lines it printed */
static double now(void);
static double last_ms;              /* zp_respond's time in the last respond_check */

static int respond_check(Zp *z, const char *name, Ex *e, int line)
{
    int from = nlines;
    ZpLine *l = zp_line();
    zp_value(l, e);
    double t0 = now();
    zp_respond(z, counter + 1, name, l, emit, NULL);
    last_ms = 1e3 * (now() - t0);
    int ok;
    double got = read_back(from, &ok), want = ex_eval(e, sym_value, NULL);
    CHECK(ok && close_to(got, want), "line %d: %s read back as %.17g, expected %.17g", line, name, got, want);
    CHECK(!strcmp(lines[nlines - 1].name, name), "line %d: the last line is %s", line, lines[nlines - 1].name);
    return nlines - from - 1;
}

static Sym *new_sym(const char *name)
{
    Sym *s = sym_new(name, SYM_VAR, 0, NULL);
    set_val(name, 0.5 + 0.731 * fmod(strlen(name) * 0.37 + name[strlen(name) - 1] * 0.113, 1.0));
    return s;
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);   /* CPU time: the machine is shared */
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* x_{k+1} = a_k*sin(x_k)/3 + b_k*cos(x_k)/4: each level writes x_k out twice, so the text of
 * x_n has about 2^n * 25 characters; the DAG has about 6n nodes.  (A contraction, so that
 * rounding errors do not grow through the levels.) */
static Ex *doubling(int n, Sym **a, Sym **b, Ex *x)
{
    for (int k = 0; k < n; k++)
        x = ex_add(ex_div(ex_mul(ex_sym(a[k % 8]), ex_fn1(FN_SIN, x)), ex_int(3)),
                   ex_div(ex_mul(ex_sym(b[k % 8]), ex_fn1(FN_COS, x)), ex_int(4)));
    return x;
}

/* n terms k*sin(q+k) and the term pad*u' */
static Ex *sum_of(int n, int64_t pad, Ex *q, Ex *u)
{
    Ex **t = malloc((size_t)(n + 1) * sizeof *t);
    for (int i = 0; i < n; i++)
        t[i] = ex_mul(ex_int(i + 2), ex_fn1(FN_SIN, ex_add(q, ex_int(i + 1))));
    t[n] = ex_mul(ex_int(pad), u);
    Ex *e = ex_addv(n + 1, t);
    free(t);
    return e;
}

/* the length of e's text written out, from a memo of every node's (exact, in time linear in
 * the nodes: sym/print.c's counting with the lengths of the operands known) */
typedef struct Memo { Ex **key; size_t *len; size_t cap; } Memo;
static Memo memo;

static size_t *memo_slot(Ex *e, int prec)
{
    size_t h = ((size_t)(unsigned)e->id * 5 + (size_t)prec) * 0x9E3779B97F4A7C15ull >> 20;
    for (size_t i = h & (memo.cap - 1);; i = (i + 1) & (memo.cap - 1))
        if (!memo.key[i] || (memo.key[i] == e && memo.len[i] >> 60 == (size_t)prec)) {
            memo.key[i] = e;
            return &memo.len[i];
        }
}

static int plain_length(Ex *e, int prec, int top, size_t *len, void *ctx)
{
    if (top)
        return 0;
    size_t *m = memo_slot(e, prec);
    if (!(*m & ((size_t)1 << 59))) {
        ExTextHooks h = {NULL, NULL, plain_length, ctx};
        size_t n = ex_text_length(e, prec, 0, 1, &h, SIZE_MAX);
        *m = (size_t)prec << 60 | (size_t)1 << 59 | n;
    }
    *len = *m & (((size_t)1 << 59) - 1);
    return 1;
}

static size_t written_length(Ex *e)
{
    memo.cap = (size_t)1 << 16;
    memo.key = calloc(memo.cap, sizeof *memo.key);
    memo.len = calloc(memo.cap, sizeof *memo.len);
    ExTextHooks h = {NULL, NULL, plain_length, NULL};
    size_t n = ex_text_length(e, 0, 1, 0, &h, SIZE_MAX);
    free(memo.key);
    free(memo.len);
    return n;
}

static int taken_z3(const char *name, void *ctx)
{
    (void)ctx;
    return !strcmp(name, "z3") || !strcmp(name, "z4");
}

int main(void)
{
    ex_init();
    Sym *a[8], *b[8];
    char nm[16];
    for (int i = 0; i < 8; i++) {
        snprintf(nm, sizeof nm, "a%d", i);
        a[i] = new_sym(nm);
        snprintf(nm, sizeof nm, "b%d", i);
        b[i] = new_sym(nm);
    }
    Sym *sq = new_sym("q"), *su = new_sym("u'");
    Ex *q = ex_sym(sq), *u = ex_sym(su);

    /* 1. a small response is printed as it is, without z's */
    {
        Zp *z = zp_new();
        Ex *e = ex_add(ex_mul(ex_sym(a[0]), ex_fn1(FN_SIN, q)), ex_div(u, ex_int(3)));
        CHECK(respond_check(z, "Zero", e, __LINE__) == 0, "z's in a small response");
        CHECK(!strcmp(lines[nlines - 1].text, ex_to_text(e)), "small response '%s' != '%s'", lines[nlines - 1].text,
              ex_to_text(e));
        CHECK(zp_count(z) == 0, "%d z's", zp_count(z));
        zp_free(z);
        clear_lines();
    }

    /* 2. the threshold: a line of exactly 20,000 characters has no z's, one more has */
    {
        int have[2] = {0, 0};
        for (int n = 900; n < 1300 && !(have[0] && have[1]); n++) {
            size_t fl = strlen("-> (1) x = ") + strlen(ex_to_text(sum_of(n, 1, q, u)));
            if (fl < 19900) {
                n += (int)((19900 - fl) / 20);
                continue;
            }
            int64_t pad = 1;
            for (int d = 1; d < 18; d++) {      /* pad*u' with pad = 10^d: one character more each */
                pad *= 10;
                Ex *f = sum_of(n, pad, q, u);
                fl = strlen("-> (1) x = ") + strlen(ex_to_text(f));
                if ((fl != 20000 && fl != 20001) || have[fl - 20000])
                    continue;
                have[fl - 20000] = 1;
                Zp *z = zp_new();
                int zs = respond_check(z, "x", f, __LINE__);
                CHECK(fl == 20000 ? zs == 0 : zs > 0, "a line of %zu characters has %d z's", fl, zs);
                CHECK(fl == 20001 || !strcmp(lines[nlines - 1].text, ex_to_text(f)), "the 20,000 line changed");
                CHECK(longest <= ZP_LIMIT, "a line of %zu characters", longest);
                zp_free(z);
                clear_lines();
            }
        }
        CHECK(have[0] && have[1], "no lines of 20,000 and 20,001 characters built");
    }

    /* 3. a DAG whose written form is gigabytes: printed from its nodes */
    {
        Zp *z = zp_new();
        counter = 0;
        longest = total = 0;
        Ex *x = doubling(30, a, b, q);          /* 2^30 * ~40 characters written out */
        size_t plain = written_length(x);
        int zs = respond_check(z, "Big", x, __LINE__);
        CHECK(plain > (size_t)1e10, "the written form has %zu characters", plain);
        CHECK(longest <= ZP_LIMIT, "a line of %zu characters", longest);
        CHECK(zs >= 1 && zs < 200, "%d z's", zs);
        printf("doubling n=30: %zu characters written out, %zu nodes; %d z's, %zu characters, longest line %zu, "
               "%.1f ms\n", plain, ex_dag_size(1, &x), zs, total, longest, last_ms);
        /* deeper: the text has ~4e31 characters; time and size grow with the nodes */
        Ex *y = doubling(100, a, b, q);
        longest = total = 0;
        zs = respond_check(z, "Bigger", y, __LINE__);
        CHECK(longest <= ZP_LIMIT, "a line of %zu characters", longest);
        printf("doubling n=100 (after n=30, reusing its z's): %zu nodes; %d z's, %zu characters, %.1f ms\n",
               ex_dag_size(1, &y), zs, total, last_ms);
        /* 4. reuse: a later response that contains the first one's subexpressions names no
         * new z for them, and its text mentions the earlier z's */
        int before = zp_count(z);
        Ex *w = ex_mul(ex_fn1(FN_SIN, u), x);
        zs = respond_check(z, "Again", w, __LINE__);
        CHECK(zs <= 1, "%d new z's for a response made of an old one", zs);
        CHECK(zp_count(z) <= before + 1, "z's %d -> %d", before, zp_count(z));
        const char *name = zp_name_of(z, x);
        CHECK(!name || strstr(lines[nlines - 1].text, name), "'%s' does not use %s", lines[nlines - 1].text,
              name ? name : "?");
        /* 5. a z built from u' is not reused once u' is defined again; the others are */
        Ex *xu = doubling(22, a, b, ex_add(q, u));      /* every z of it mentions u' */
        int nz0 = zp_count(z);
        zs = respond_check(z, "WithU", xu, __LINE__);
        int nz1 = zp_count(z);
        CHECK(zs > 0 && nz1 == nz0 + zs, "WithU: %d z's, %d -> %d", zs, nz0, nz1);
        zp_redefined(z, sq);                            /* q is in every z */
        CHECK(zp_count(z) == 0, "%d z's survived the redefinition of q", zp_count(z));
        zs = respond_check(z, "WithU1", xu, __LINE__);
        CHECK(zs > 0 && zp_count(z) == zs, "WithU1: %d z's", zs);
        nz0 = zp_count(z);
        zp_redefined(z, sym_new("r", SYM_VAR, 0, NULL));   /* in no z */
        CHECK(zp_count(z) == nz0, "a redefinition of r dropped z's");
        respond_check(z, "Big2", x, __LINE__);
        nz0 = zp_count(z);
        zs = respond_check(z, "WithU1b", xu, __LINE__);
        CHECK(zs == 0, "WithU1b: %d new z's", zs);
        zp_redefined(z, su);                            /* in the z's of xu, not of x */
        CHECK(zp_count(z) < nz0 && zp_count(z) > 0, "%d -> %d z's after u' is defined again", nz0, zp_count(z));
        CHECK(zp_name_of(z, xu) == NULL, "xu keeps its name");
        /* the values of the z's before: the ones read back now must be new definitions */
        zs = respond_check(z, "WithU2", xu, __LINE__);
        CHECK(zs > 0, "no new z's after the redefinition");
        for (int i = nlines - zs - 1; i < nlines - 1; i++)
            for (int j = 0; j < nlines - zs - 1; j++)
                CHECK(strcmp(lines[i].name, lines[j].name), "%s defined twice", lines[i].name);
        zp_free(z);
        clear_lines();
    }

    /* 6. the script's names are skipped */
    {
        Zp *z = zp_new();
        zp_set_taken(z, taken_z3, NULL);
        zp_set_limits(z, 300, 60);
        longest = 0;
        respond_check(z, "T", doubling(12, a, b, q), __LINE__);
        int has3 = 0, has5 = 0;
        for (int i = 0; i < nlines; i++) {
            has3 |= !strcmp(lines[i].name, "z3") || !strcmp(lines[i].name, "z4");
            has5 |= !strcmp(lines[i].name, "z5");
        }
        CHECK(!has3 && has5, "z3 or z4 defined, or no z5");
        CHECK(longest <= 300, "a line of %zu characters", longest);
        zp_free(z);
        clear_lines();
    }

    /* 7. small limits: many z's, every line within the limit */
    for (int lim = 120; lim <= 2000; lim *= 2) {
        Zp *z = zp_new();
        zp_set_limits(z, lim, lim / 4);
        longest = 0;
        int zs = respond_check(z, "S", doubling(16, a, b, q), __LINE__);
        CHECK(longest <= (size_t)lim, "limit %d: a line of %zu characters", lim, longest);
        CHECK(zs > 0, "limit %d: no z's", lim);
        zp_free(z);
        clear_lines();
    }

    /* 8. wide nodes: a sum of 6,000 short terms, a product of 4,000 factors, a max of 5,000
     * arguments: split into parts */
    {
        int n = 6000;
        Ex **t = malloc((size_t)n * sizeof *t);
        Sym **s = malloc((size_t)n * sizeof *s);
        for (int i = 0; i < n; i++) {
            snprintf(nm, sizeof nm, "c%d", i);
            s[i] = new_sym(nm);
            t[i] = ex_mul(ex_sym(s[i]), i % 3 ? q : ex_fn1(FN_COS, q));
        }
        Zp *z = zp_new();
        longest = 0;
        Ex *sum = ex_addv(n, t);
        int zs = respond_check(z, "Wide", sum, __LINE__);
        CHECK(longest <= ZP_LIMIT && zs >= 3, "sum: longest %zu, %d z's", longest, zs);
        Ex *dsum = ex_mul(sum, ex_fn1(FN_SIN, u));
        for (int i = 0; i < 4000; i++)
            t[i] = ex_powi(ex_add(ex_sym(s[i]), ex_int(1)), i % 2 ? -1 : 1);
        longest = 0;
        zs = respond_check(z, "WideProduct", ex_mulv(4000, t), __LINE__);
        CHECK(longest <= ZP_LIMIT && zs >= 2, "product: longest %zu, %d z's", longest, zs);
        for (int i = 0; i < 5000; i++)
            t[i] = ex_sym(s[i]);
        longest = 0;
        zs = respond_check(z, "WideMax", ex_fn(FN_MAX, 5000, t), __LINE__);
        CHECK(longest <= ZP_LIMIT && zs >= 2, "max: longest %zu, %d z's", longest, zs);
        /* the sum again, in a product: its parts are reused */
        zs = respond_check(z, "WideAgain", dsum, __LINE__);
        CHECK(zs == 0, "%d new z's for the sum again", zs);
        /* 9. a vector-like line: three coefficients of 8,000 characters each and text between */
        Ex *c1 = ex_addv(1300, t), *c2 = ex_addv(1300, t + 1300), *c3 = ex_mul(ex_int(2), ex_addv(1300, t + 1500));
        int from = nlines;
        ZpLine *l = zp_line();
        zp_factor(l, c1);
        zp_text(l, "*Nx> + ");
        zp_factor(l, c2);
        zp_text(l, "*Ny> - ");
        zp_factor(l, c3);
        zp_text(l, "*Nz>");
        ZpLine *lp = zp_line();
        zp_factor(lp, c1);
        zp_text(lp, "*Nx> + ");
        zp_factor(lp, c2);
        zp_text(lp, "*Ny> - ");
        zp_factor(lp, c3);
        zp_text(lp, "*Nz>");
        char *plain = zp_plain(lp);
        CHECK(strlen(plain) > ZP_LIMIT, "the vector's plain text has %zu characters", strlen(plain));
        longest = 0;
        zp_respond(z, counter + 1, "v>", l, emit, NULL);
        CHECK(longest <= ZP_LIMIT && nlines - from > 1, "vector: longest %zu, %d lines", longest, nlines - from);
        const char *vt = lines[nlines - 1].text;
        CHECK(strstr(vt, "*Nx> + ") && strstr(vt, "*Ny> - ") && strstr(vt, "*Nz>"), "vector line '%.200s'", vt);
        free(t);
        free(s);
        zp_free(z);
        clear_lines();
    }

    /* 11. a DAG of 100,000 nodes with much sharing (each node sin(x)*y/2 + cos(y)/3 of two
     * earlier ones at random), the response the sum of the last 40: time and size */
    {
        int n = 100000;
        Ex **v = malloc((size_t)n * sizeof *v);
        for (int i = 0; i < 16; i++)
            v[i] = ex_sym(i < 8 ? a[i] : b[i - 8]);
        uint64_t r = 12345;
        for (int i = 16; i < n; i++) {
            r = r * 6364136223846793005ull + 1442695040888963407ull;
            Ex *x = v[(r >> 33) % (uint64_t)i], *y = v[(r >> 13) % (uint64_t)i];
            v[i] = ex_add(ex_div(ex_mul(ex_fn1(FN_SIN, x), y), ex_int(2)), ex_div(ex_fn1(FN_COS, y), ex_int(3)));
        }
        Ex *e = ex_addv(40, v + n - 40);
        Zp *z = zp_new();
        longest = total = 0;
        size_t nodes = ex_dag_size(1, &e);
        int zs = respond_check(z, "Mesh", e, __LINE__);
        CHECK(longest <= ZP_LIMIT, "a line of %zu characters", longest);
        printf("random DAG: %zu nodes, %d z's, %zu characters (%.1f per node), longest line %zu, %.0f ms\n", nodes, zs,
               total, (double)total / (double)nodes, longest, last_ms);
        free(v);
        zp_free(z);
        clear_lines();
    }

    /* 10. zp_negative says whether the text begins with '-' */
    {
        Ex *ex[] = {ex_int(-3), ex_rat(-1, 2), ex_int(2), ex_neg(q), ex_mul(ex_int(-2), ex_mul(q, u)),
                    ex_sub(u, q), ex_sub(q, u), ex_neg(ex_fn1(FN_SIN, q)), ex_pow(ex_int(-2), q),
                    ex_div(ex_int(-1), q), ex_powi(ex_neg(q), 3), ex_float(-0.25, NULL), ex_neg(ex_sub(q, u))};
        for (size_t i = 0; i < sizeof ex / sizeof *ex; i++) {
            const char *s = ex_to_text(ex[i]);
            CHECK(zp_negative(ex[i]) == (s[0] == '-' && ex[i]->kind != EX_ADD), "zp_negative(%s) = %d", s,
                  zp_negative(ex[i]));
        }
    }

    printf("%d checks, %d failed\n", checks, fails);
    return fails != 0;
}
