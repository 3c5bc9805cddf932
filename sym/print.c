/* sym/print.c - expressions as MotionGenesis text (transcript, language.md
 * 11.1) and as code: C, MATLAB/Octave, Python (the ExLang table). */
#include "expr.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* count: only n grows (the length of the text, nothing written); over: n passed stop */
typedef struct Buf { char *s; size_t n, cap; int count, over; size_t stop; } Buf;

static void put(Buf *b, const char *s)
{
    size_t k = strlen(s);
    if (b->count) {
        b->n += k;
        b->over |= b->n > b->stop;
        return;
    }
    if (b->n + k + 1 > b->cap) {
        b->cap = (b->n + k + 1) * 2;
        b->s = xrealloc(b->s, b->cap);
    }
    memcpy(b->s + b->n, s, k + 1);
    b->n += k;
}

static char *finish(Buf *b)
{
    char *r = arena_strdup(b->s ? b->s : "");
    free(b->s);
    return r;
}

typedef struct Printer {
    Buf b;
    const ExLang *lang;         /* NULL: MotionGenesis text; else the target language */
    SymCNameFn cname;
    ExCNameFn node_name;        /* C: identifiers of common subexpressions, or NULL */
    Ex *root;                   /* the node being printed, never replaced by its own name */
    void *ctx;
    const ExTextHooks *hooks;   /* MotionGenesis text with named subexpressions, or NULL */
} Printer;

/* the node printed in e's place (a wide node split by sym/zprint.c) */
static Ex *aliased(Printer *p, Ex *e)
{
    Ex *a;
    if (p->hooks && p->hooks->alias && e->kind != EX_NUM && e->kind != EX_SYM && (a = p->hooks->alias(e, p->ctx)))
        return a;
    return e;
}

/* the identifier that stands for e, if any */
static const char *named(Printer *p, Ex *e)
{
    if (!p->node_name || e == p->root || e->kind == EX_NUM || e->kind == EX_SYM)
        return NULL;
    return p->node_name(e, p->ctx);
}

enum { P_ADD = 1, P_MUL = 2, P_POW = 3, P_ATOM = 4 };

static int text_digits = 7;

void ex_set_digits(int n) { text_digits = n < 1 ? 1 : n > 17 ? 17 : n; }

/* up to 7 significant digits (or SetDigits's); an E exponent when |v| >= 1E7 or < 1E-4, and
 * when fewer digits cannot write the number without one (%G) */
static void put_double_text(Buf *b, double v)
{
    char t[64];
    double a = fabs(v);
    snprintf(t, sizeof t, "%.*G", text_digits, v);
    if (text_digits > 7 && a >= 1E7 && isfinite(a) && !strchr(t, 'E')) {
        /* %G writes 1.5E8 as 150000000 with 15 digits: the E form, trailing zeros removed */
        snprintf(t, sizeof t, "%.*E", text_digits - 1, v);
        char *e = strchr(t, 'E'), *z = e;
        while (z > t && z[-1] == '0')
            z--;
        if (z > t && z[-1] == '.')
            z--;
        memmove(z, e, strlen(e) + 1);
    }
    put(b, t);
}

const ExLang ex_langs[LANG_COUNT] = {
    {LANG_C, "pow", "sqrt", "HUGE_VAL", "(-HUGE_VAL)", "NAN"},
    {LANG_M, "power", "sqrt", "Inf", "(-Inf)", "NaN"},
    {LANG_PY, "pow", "sqrt", "inf", "(-inf)", "nan"},      /* math.pow: a domain error raises */
};

const ExLang *ex_lang(LangId id) { return &ex_langs[id]; }

static void put_double_c(Buf *b, const ExLang *lang, double v)
{
    char t[64];
    if (isinf(v)) {
        put(b, v > 0 ? lang->inf : lang->neg_inf);
        return;
    }
    if (isnan(v)) {
        put(b, lang->nan);
        return;
    }
    snprintf(t, sizeof t, "%.17g", v);
    if (!strpbrk(t, ".eEn"))
        strcat(t, ".0");
    put(b, t);
}

char *num_to_text(Num n)
{
    Buf b = {0};
    char t[64];
    if (n.flt) {
        if (n.text)
            put(&b, n.text);
        else
            put_double_text(&b, n.f);
    } else if (n.q == 1) {
        snprintf(t, sizeof t, "%lld", (long long)n.p);
        put(&b, t);
    } else {
        snprintf(t, sizeof t, "%lld/%lld", (long long)n.p, (long long)n.q);
        put(&b, t);
    }
    return finish(&b);
}

/* a non-negative number; `alone` in C means it is not multiplied by a double */
static void put_num(Printer *p, Num n, int alone)
{
    char t[80];
    if (n.flt) {
        if (n.text)
            put(&p->b, n.text);
        else if (p->lang)
            put_double_c(&p->b, p->lang, n.f);
        else
            put_double_text(&p->b, n.f);
        return;
    }
    if (n.q == 1)
        snprintf(t, sizeof t, p->lang && alone ? "%lld.0" : "%lld", (long long)n.p);
    else
        snprintf(t, sizeof t, p->lang ? "%lld.0/%lld" : "%lld/%lld", (long long)n.p, (long long)n.q);
    put(&p->b, t);
}

static void print(Printer *p, Ex *e, int prec, int top);

static int num_prec(Num n)
{
    if (num_sign(n) < 0)
        return P_ADD;
    if (!n.flt && n.q != 1)
        return P_MUL;
    return P_ATOM;
}

static void print_num(Printer *p, Num n, int prec)
{
    int np = num_prec(n);
    int paren = np < prec || (p->lang && np == P_MUL && prec >= P_MUL);
    if (paren)
        put(&p->b, "(");
    if (num_sign(n) < 0) {
        put(&p->b, "-");
        n = num_neg(n);
    }
    put_num(p, n, 1);
    if (paren)
        put(&p->b, ")");
}

/* base^k for a rational k > 0 */
static void print_power(Printer *p, Ex *base, Num k)
{
    const char *nm;
    Ex *pn;
    if (p->node_name && !(num_is_int(k) && k.p <= 3) && (pn = ex_find_power(base, k)) && (nm = named(p, pn))) {
        put(&p->b, nm);                     /* a common sqrt(...) or pow(...) factor */
        return;
    }
    if (num_is_one(k)) {
        print(p, base, P_MUL + 1, 0);
        return;
    }
    if (!k.flt && k.p == 1 && k.q == 2) {
        put(&p->b, p->lang ? p->lang->sqrt : "sqrt");
        put(&p->b, "(");
        print(p, base, 0, 0);
        put(&p->b, ")");
        return;
    }
    if (p->lang) {
        if (num_is_int(k) && k.p <= 3) {
            for (int64_t i = 0; i < k.p; i++) {
                if (i)
                    put(&p->b, "*");
                print(p, base, P_POW, 0);
            }
            return;
        }
        put(&p->b, p->lang->pow);
        put(&p->b, "(");
        print(p, base, 0, 0);
        put(&p->b, ", ");
        if (k.flt || k.q != 1) {
            char t[64];
            if (k.flt)
                snprintf(t, sizeof t, "%.17g", k.f);
            else
                snprintf(t, sizeof t, "%lld.0/%lld", (long long)k.p, (long long)k.q);
            put(&p->b, t);
        } else {
            put_num(p, k, 1);
        }
        put(&p->b, ")");
        return;
    }
    print(p, base, P_POW + 1, 0);
    put(&p->b, "^");
    if (k.flt || k.q != 1) {
        put(&p->b, "(");
        put_num(p, k, 0);
        put(&p->b, ")");
    } else {
        put_num(p, k, 0);
    }
}

/* c * prod bases[i]^exps[i] for c >= 0 (the sign is printed by the caller) */
static void print_prod(Printer *p, Num c, int n, Ex **bases, const Num *exps, int prec)
{
    int nnum = 0, nden = 0;
    for (int i = 0; i < n; i++) {
        if (num_sign(exps[i]) > 0)
            nnum++;
        else
            nden++;
    }
    Num cn = c, cd = num_int(1);
    if (!c.flt && c.q != 1) {
        cn = num_int(c.p);
        cd = num_int(c.q);
    }
    int has_cd = !num_is_one(cd);
    int paren = prec > P_MUL;
    if (paren)
        put(&p->b, "(");
    int first = 1;
    if (!num_is_one(cn) || (cn.flt && cn.text) || nnum == 0) {        /* 1.0*x as written */
        put_num(p, cn, nnum == 0 && !p->lang);
        first = 0;
    }
    for (int i = 0; i < n; i++) {
        if (num_sign(exps[i]) <= 0)
            continue;
        if (!first)
            put(&p->b, "*");
        first = 0;
        print_power(p, bases[i], exps[i]);
    }
    if (nden + has_cd > 0) {
        put(&p->b, "/");
        int many = nden + has_cd > 1 || (nden == 1 && has_cd == 0 && 0);
        /* one denominator factor with a power needs no parentheses in text (x/r^2), but in C x*x does */
        if (!many && nden == 1 && p->lang) {
            for (int i = 0; i < n; i++) {
                Num k = exps[i];
                if (num_sign(k) < 0 && !(num_is_int(k) && k.p == -1) && num_is_int(k) && k.p >= -3)
                    many = 1;
            }
        }
        if (many)
            put(&p->b, "(");
        int f = 1;
        if (has_cd) {
            put_num(p, cd, 0);
            f = 0;
        }
        for (int i = 0; i < n; i++) {
            Num k = exps[i];
            if (num_sign(k) > 0)
                continue;
            if (!f)
                put(&p->b, "*");
            f = 0;
            print_power(p, bases[i], num_neg(k));
        }
        if (many)
            put(&p->b, ")");
    }
    if (paren)
        put(&p->b, ")");
}

/* |coef| * factors of a product */
static void print_mul_abs(Printer *p, Ex *e, int prec)
{
    Num c = e->u.mul.coef;
    if (num_sign(c) < 0)
        c = num_neg(c);
    print_prod(p, c, e->u.mul.n, e->u.mul.bases, e->u.mul.exps, prec);
}

static void print_term(Printer *p, Num c, Ex *t, int first, int top)
{
    int neg = num_sign(c) < 0;
    const char *plus = top && !p->lang ? " + " : p->lang ? " + " : "+";
    const char *minus = top && !p->lang ? " - " : p->lang ? " - " : "-";
    if (first)
        put(&p->b, neg ? "-" : "");
    else
        put(&p->b, neg ? minus : plus);
    if (neg)
        c = num_neg(c);
    /* c*t as one product, so that rational coefficients print as p*t/q
     * (a term of a sum is a product with coefficient 1, or a lone factor) */
    Num one = num_int(1);
    if (!named(p, t))
        t = aliased(p, t);
    if (t->kind == EX_MUL && !named(p, t))
        print_prod(p, c, t->u.mul.n, t->u.mul.bases, t->u.mul.exps, P_MUL);
    else
        print_prod(p, c, 1, &t, &one, P_MUL);
}

static void print(Printer *p, Ex *e, int prec, int top)
{
    if (p->b.over)
        return;
    const char *nm = named(p, e);
    if (nm) {
        put(&p->b, nm);
        return;
    }
    if (p->hooks) {
        size_t k;
        if (p->b.count && e != p->root && e->kind != EX_NUM && e->kind != EX_SYM && p->hooks->length &&
            p->hooks->length(e, prec, top, &k, p->ctx)) {
            p->b.n += k;                    /* a child whose length is known: not walked again */
            p->b.over |= p->b.n > p->b.stop;
            return;
        }
        e = aliased(p, e);
    }
    switch (e->kind) {
    case EX_NUM:
        print_num(p, e->u.num, prec);
        return;
    case EX_SYM:
        if (p->lang)
            put(&p->b, p->cname(e->u.sym, p->ctx));
        else
            put(&p->b, e->u.sym->name);
        return;
    case EX_ADD: {
        int paren = prec > P_ADD;
        if (paren)
            put(&p->b, "(");
        for (int i = 0; i < e->u.add.n; i++)
            print_term(p, e->u.add.coefs[i], e->u.add.terms[i], i == 0, top && !paren);
        Num c = e->u.add.coef;
        if (!num_is_zero(c)) {
            int neg = num_sign(c) < 0;
            put(&p->b, top && !paren && !p->lang ? (neg ? " - " : " + ") : p->lang ? (neg ? " - " : " + ") : (neg ? "-" : "+"));
            put_num(p, neg ? num_neg(c) : c, 1);
        }
        if (paren)
            put(&p->b, ")");
        return;
    }
    case EX_MUL: {
        int neg = num_sign(e->u.mul.coef) < 0;
        if (neg) {
            int paren = prec > P_ADD;
            if (paren)
                put(&p->b, "(");
            put(&p->b, "-");
            print_mul_abs(p, e, P_MUL);
            if (paren)
                put(&p->b, ")");
            return;
        }
        if (num_is_one(e->u.mul.coef) && e->u.mul.n == 1 && num_sign(e->u.mul.exps[0]) > 0) {
            int paren = prec > P_POW && !(p->lang && 0);
            Num k = e->u.mul.exps[0];
            int fn_like = !k.flt && k.p == 1 && k.q == 2;
            int cmul = p->lang && num_is_int(k) && k.p <= 3;
            if (fn_like || (p->lang && !cmul))
                paren = 0;
            if (cmul)
                paren = prec > P_MUL;
            if (paren)
                put(&p->b, "(");
            print_power(p, e->u.mul.bases[0], k);
            if (paren)
                put(&p->b, ")");
            return;
        }
        print_mul_abs(p, e, prec);
        return;
    }
    case EX_POW:
        if (p->lang) {
            put(&p->b, p->lang->pow);
            put(&p->b, "(");
            print(p, e->u.pow.base, 0, 0);
            put(&p->b, ", ");
            print(p, e->u.pow.exp, 0, 0);
            put(&p->b, ")");
        } else {
            if (prec > P_POW)
                put(&p->b, "(");
            print(p, e->u.pow.base, P_POW + 1, 0);
            put(&p->b, "^");
            print(p, e->u.pow.exp, P_POW + 1, 0);
            if (prec > P_POW)
                put(&p->b, ")");
        }
        return;
    case EX_FN:
        put(&p->b, p->lang ? fn_lang_name(e->u.fn.fn, p->lang->id) : fn_name(e->u.fn.fn));
        put(&p->b, "(");
        if (p->lang && (e->u.fn.fn == FN_MIN || e->u.fn.fn == FN_MAX) && e->u.fn.n > 2) {
            /* fmin takes two arguments: nest */
            for (int i = 0; i < e->u.fn.n - 1; i++) {
                print(p, e->u.fn.args[i], 0, 0);
                put(&p->b, ", ");
                if (i < e->u.fn.n - 2) {
                    put(&p->b, fn_lang_name(e->u.fn.fn, p->lang->id));
                    put(&p->b, "(");
                }
            }
            print(p, e->u.fn.args[e->u.fn.n - 1], 0, 0);
            for (int i = 0; i < e->u.fn.n - 2; i++)
                put(&p->b, ")");
        } else {
            for (int i = 0; i < e->u.fn.n; i++) {
                if (i)
                    put(&p->b, p->lang ? ", " : ",");
                print(p, e->u.fn.args[i], 0, 0);
            }
        }
        put(&p->b, ")");
        return;
    }
    unreachable();
}

char *ex_to_text(Ex *e)
{
    Printer p = {{0}, NULL, NULL, NULL, NULL, NULL, NULL};
    print(&p, e, 0, 1);
    return finish(&p.b);
}

static Printer text_printer(Ex *e, int own, const ExTextHooks *h)
{
    Printer p = {{0}, NULL, NULL, NULL, NULL, NULL, NULL};
    if (h) {
        p.hooks = h;
        p.node_name = h->name;
        p.ctx = h->ctx;
        p.root = own ? e : NULL;
    }
    return p;
}

size_t ex_text_length(Ex *e, int prec, int top, int own, const ExTextHooks *h, size_t stop)
{
    Printer p = text_printer(e, own, h);
    p.b.count = 1;
    p.b.stop = stop;
    print(&p, e, prec, top);
    return p.b.n;
}

char *ex_text_hooked(Ex *e, int prec, int top, int own, const ExTextHooks *h, size_t *len)
{
    Printer p = text_printer(e, own, h);
    print(&p, e, prec, top);
    if (!p.b.s)
        p.b.s = xmalloc(1), p.b.s[0] = 0;
    if (len)
        *len = p.b.n;
    return p.b.s;
}

char *ex_to_code_named(Ex *e, const ExLang *lang, SymCNameFn name, ExCNameFn node_name, void *ctx)
{
    Printer p = {{0}, lang, name, node_name, node_name ? e : NULL, ctx, NULL};
    print(&p, e, 0, 1);
    return finish(&p.b);
}

char *ex_to_code(Ex *e, const ExLang *lang, SymCNameFn name, void *ctx)
{
    return ex_to_code_named(e, lang, name, NULL, ctx);
}

char *ex_to_c(Ex *e, SymCNameFn name, void *ctx) { return ex_to_code(e, &ex_langs[LANG_C], name, ctx); }

char *ex_to_c_named(Ex *e, SymCNameFn name, ExCNameFn node_name, void *ctx)
{
    return ex_to_code_named(e, &ex_langs[LANG_C], name, node_name, ctx);
}
