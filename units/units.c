/* units/units.c - the unit table of language.md 9.3, dimension arithmetic,
 * the SI dimension strings of 9.6 and the unit-expression parser of 9.2.
 * A leaf module without state: every function works on values passed in,
 * so the compiler and the runtime (--set) can both link it.
 */
#include "units.h"

#include <assert.h>
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* {==== the table of 9.3 ==== */

typedef struct UnitDef {
    const char *name;                  /* spelling of 9.3; matched case-insensitively */
    double factor;                     /* SI value of one unit (the table's double literal) */
    signed char m, l, t;               /* exponents of kg, m, s */
    unsigned char angle;               /* 1 for angle units and rpm (rev/min) */
} UnitDef;

/* ORDER: within a quantity, as in 9.3; on equal edit distance the earlier
 * entry is suggested first, so mass comes before force (lbs -> lbm). */
static const UnitDef units[] = {
    /* length */
    {"m", 1, 0, 1, 0, 0}, {"meter", 1, 0, 1, 0, 0}, {"meters", 1, 0, 1, 0, 0},
    {"metre", 1, 0, 1, 0, 0}, {"metres", 1, 0, 1, 0, 0},
    {"cm", 0.01, 0, 1, 0, 0}, {"mm", 0.001, 0, 1, 0, 0}, {"km", 1000, 0, 1, 0, 0},
    {"inch", 0.0254, 0, 1, 0, 0}, {"inches", 0.0254, 0, 1, 0, 0}, {"in", 0.0254, 0, 1, 0, 0},
    {"ft", 0.3048, 0, 1, 0, 0}, {"foot", 0.3048, 0, 1, 0, 0}, {"feet", 0.3048, 0, 1, 0, 0},
    {"yard", 0.9144, 0, 1, 0, 0}, {"yards", 0.9144, 0, 1, 0, 0}, {"yd", 0.9144, 0, 1, 0, 0},
    {"mile", 1609.344, 0, 1, 0, 0}, {"miles", 1609.344, 0, 1, 0, 0},
    /* mass */
    {"kg", 1, 1, 0, 0, 0}, {"kilogram", 1, 1, 0, 0, 0}, {"kilograms", 1, 1, 0, 0, 0},
    {"g", 0.001, 1, 0, 0, 0}, {"gram", 0.001, 1, 0, 0, 0}, {"grams", 0.001, 1, 0, 0, 0},
    {"mg", 1.0E-6, 1, 0, 0, 0},
    {"tonne", 1000, 1, 0, 0, 0}, {"tonnes", 1000, 1, 0, 0, 0},
    {"metricTon", 1000, 1, 0, 0, 0}, {"metric_ton", 1000, 1, 0, 0, 0},
    {"lbm", 0.45359237, 1, 0, 0, 0}, {"lb_m", 0.45359237, 1, 0, 0, 0},
    {"ozm", 0.028349523125, 1, 0, 0, 0}, {"oz_m", 0.028349523125, 1, 0, 0, 0},
    {"slug", 14.593902937206365, 1, 0, 0, 0}, {"slugs", 14.593902937206365, 1, 0, 0, 0},
    {"ton", 907.18474, 1, 0, 0, 0}, {"tons", 907.18474, 1, 0, 0, 0},
    {"usTon", 907.18474, 1, 0, 0, 0},
    /* time */
    {"s", 1, 0, 0, 1, 0}, {"sec", 1, 0, 0, 1, 0}, {"secs", 1, 0, 0, 1, 0},
    {"second", 1, 0, 0, 1, 0}, {"seconds", 1, 0, 0, 1, 0},
    {"ms", 0.001, 0, 0, 1, 0},
    {"min", 60, 0, 0, 1, 0}, {"minute", 60, 0, 0, 1, 0}, {"minutes", 60, 0, 0, 1, 0},
    {"hr", 3600, 0, 0, 1, 0}, {"hour", 3600, 0, 0, 1, 0}, {"hours", 3600, 0, 0, 1, 0},
    {"day", 86400, 0, 0, 1, 0}, {"days", 86400, 0, 0, 1, 0},
    /* angle (dimensionless) */
    {"rad", 1, 0, 0, 0, 1}, {"radian", 1, 0, 0, 0, 1}, {"radians", 1, 0, 0, 0, 1},
    {"deg", 0.017453292519943295, 0, 0, 0, 1},
    {"degree", 0.017453292519943295, 0, 0, 0, 1},
    {"degrees", 0.017453292519943295, 0, 0, 0, 1},
    {"rev", 6.283185307179586, 0, 0, 0, 1},
    {"revolution", 6.283185307179586, 0, 0, 0, 1},
    {"revolutions", 6.283185307179586, 0, 0, 0, 1},
    /* angular rate, frequency */
    {"rpm", 0.10471975511965977, 0, 0, -1, 1},
    {"Hz", 1, 0, 0, -1, 0},
    /* force, energy, power */
    {"N", 1, 1, 1, -2, 0}, {"newton", 1, 1, 1, -2, 0}, {"newtons", 1, 1, 1, -2, 0},
    {"kN", 1000, 1, 1, -2, 0},
    {"lbf", 4.4482216152605, 1, 1, -2, 0},
    {"J", 1, 1, 2, -2, 0}, {"joule", 1, 1, 2, -2, 0}, {"joules", 1, 1, 2, -2, 0},
    {"kJ", 1000, 1, 2, -2, 0},
    {"W", 1, 1, 2, -3, 0}, {"watt", 1, 1, 2, -3, 0}, {"watts", 1, 1, 2, -3, 0},
    {"kW", 1000, 1, 2, -3, 0},
    /* dimensionless */
    {"noUnits", 1, 0, 0, 0, 0},
};
enum { N_UNITS = sizeof units / sizeof units[0] };

/* Names that 9.3 rejects as ambiguous, with the hint of their message. */
static const struct { const char *name, *hint; } ambiguous[] = {
    {"lb", "write lbm (mass) or lbf (force)"},
    {"oz", "write ozm (mass) or lbf (force)"},
};

/* }==== */

/* {==== dimensions ==== */

static long long gcd_ll(long long a, long long b)
{
    if (a < 0) a = -a;
    if (b < 0) b = -b;
    while (b) { long long r = a % b; a = b; b = r; }
    return a;
}

/* The denominator of exponent i; 0 (a zero-initialised UDim) counts as 1. */
static long long den_of(const UDim *d, int i)
{
    return d->den[i] > 0 ? d->den[i] : 1;
}

/* Store num/den (den > 0) reduced as exponent i of d. */
static void set_exp(UDim *d, int i, long long num, long long den)
{
    long long g = gcd_ll(num, den);
    if (g == 0) g = 1;
    d->num[i] = (int)(num / g);
    d->den[i] = (int)(den / g);
    if (d->num[i] == 0) d->den[i] = 1;
}

UDim udim_none(void)
{
    UDim d;
    for (int i = 0; i < UD_N; i++) { d.num[i] = 0; d.den[i] = 1; }
    return d;
}

UDim udim_base(int which)
{
    UDim d = udim_none();
    if (which >= 0 && which < UD_N) d.num[which] = 1;
    return d;
}

/* sign = +1 for a product, -1 for a quotient */
static UDim add_exps(UDim a, UDim b, int sign)
{
    UDim d;
    for (int i = 0; i < UD_N; i++) {
        long long ad = den_of(&a, i), bd = den_of(&b, i);
        set_exp(&d, i, a.num[i] * bd + sign * b.num[i] * ad, ad * bd);
    }
    return d;
}

UDim udim_mul(UDim a, UDim b) { return add_exps(a, b, 1); }
UDim udim_div(UDim a, UDim b) { return add_exps(a, b, -1); }

UDim udim_pow(UDim a, int num, int den)
{
    assert(den > 0);
    UDim d;
    for (int i = 0; i < UD_N; i++)
        set_exp(&d, i, (long long)a.num[i] * num, den_of(&a, i) * den);
    return d;
}

int udim_eq(UDim a, UDim b)
{
    for (int i = 0; i < UD_N; i++)
        if (a.num[i] * den_of(&b, i) != b.num[i] * den_of(&a, i)) return 0;
    return 1;
}

int udim_is_none(UDim a)
{
    for (int i = 0; i < UD_N; i++)
        if (a.num[i] != 0) return 0;
    return 1;
}

/* "kg*m/s^2": positive factors joined by '*', then '/' before each negative
 * one, "1" as numerator when no factor is positive, "noUnits" for none. */
char *udim_str(UDim d, char *buf, size_t n)
{
    static const char *const base[UD_N] = {"kg", "m", "s"};   /* ORDER UD_M UD_L UD_T */
    char out[160];
    size_t len = 0;

    out[0] = '\0';
    for (int sign = 1; sign >= -1; sign -= 2) {
        for (int i = 0; i < UD_N; i++) {
            long long num = d.num[i], den = den_of(&d, i);
            if (num == 0 || (num > 0) != (sign > 0)) continue;
            if (num < 0) num = -num;
            const char *sep = sign > 0 ? (len ? "*" : "") : (len ? "/" : "1/");
            char ex[48] = "";
            if (den != 1) snprintf(ex, sizeof ex, "^(%lld/%lld)", num, den);
            else if (num != 1) snprintf(ex, sizeof ex, "^%lld", num);
            len += (size_t)snprintf(out + len, sizeof out - len, "%s%s%s", sep, base[i], ex);
        }
    }
    if (n > 0) snprintf(buf, n, "%s", len ? out : "noUnits");
    return buf;
}

/* }==== */

/* {==== names ==== */

/* Case-insensitive compare of s[0..len) with the NUL-terminated name. */
static int name_is(const char *s, size_t len, const char *name)
{
    for (size_t i = 0; i < len; i++)
        if (name[i] == '\0' || tolower((unsigned char)s[i]) != tolower((unsigned char)name[i]))
            return 0;
    return name[len] == '\0';
}

const char *unit_entry(int i, double *factor, int dim[UD_N])
{
    if (i < 0 || i >= N_UNITS)
        return NULL;
    *factor = units[i].factor;
    dim[UD_M] = units[i].m;
    dim[UD_L] = units[i].l;
    dim[UD_T] = units[i].t;
    return units[i].name;
}

static const UnitDef *find(const char *s, size_t len)
{
    for (int i = 0; i < N_UNITS; i++)
        if (name_is(s, len, units[i].name)) return &units[i];
    return NULL;
}

static UnitValue value_of(const UnitDef *u)
{
    UnitValue v;
    v.factor = u->factor;
    v.dim = udim_none();
    v.dim.num[UD_M] = u->m;
    v.dim.num[UD_L] = u->l;
    v.dim.num[UD_T] = u->t;
    v.angle = u->angle;
    return v;
}

int unit_lookup(const char *name, UnitValue *out)
{
    const UnitDef *u = find(name, strlen(name));
    if (!u) return 0;
    *out = value_of(u);
    return 1;
}

enum { MAX_SUGGEST_LEN = 32 };         /* longer names are never within distance 2 */

/* Levenshtein distance, case-insensitive; a has alen <= MAX_SUGGEST_LEN chars. */
static int edit_distance(const char *a, size_t alen, const char *b)
{
    int row[MAX_SUGGEST_LEN + 1];
    for (size_t i = 0; i <= alen; i++) row[i] = (int)i;
    for (size_t j = 0; b[j]; j++) {
        int diag = row[0];
        row[0] = (int)j + 1;
        for (size_t i = 1; i <= alen; i++) {
            int up = row[i];
            int same = tolower((unsigned char)a[i - 1]) == tolower((unsigned char)b[j]);
            int best = diag + !same;
            if (up + 1 < best) best = up + 1;
            if (row[i - 1] + 1 < best) best = row[i - 1] + 1;
            row[i] = best;
            diag = up;
        }
    }
    return row[alen];
}

/* The table name nearest to s[0..len): distance <= 2 and less than half of
 * len. Ties go to the name closest in length, then to the earlier entry. */
static const char *suggest(const char *s, size_t len)
{
    const char *best = NULL;
    int bestd = 3, bestlen = 0;
    if (len > MAX_SUGGEST_LEN) return NULL;
    for (int i = 0; i < N_UNITS; i++) {
        int d = edit_distance(s, len, units[i].name);
        int dl = abs((int)strlen(units[i].name) - (int)len);
        if (d < bestd || (d == bestd && best && dl < bestlen)) {
            best = units[i].name; bestd = d; bestlen = dl;
        }
    }
    return best && 2 * (size_t)bestd < len ? best : NULL;
}

static char *unknown_message(const char *s, size_t len, char *buf, size_t n)
{
    int w = len > 200 ? 200 : (int)len;
    const char *hint;
    if (n == 0) return buf;
    for (size_t i = 0; i < sizeof ambiguous / sizeof ambiguous[0]; i++)
        if (name_is(s, len, ambiguous[i].name)) {
            snprintf(buf, n, "ambiguous unit '%.*s'; %s", w, s, ambiguous[i].hint);
            return buf;
        }
    if ((hint = suggest(s, len)) != NULL)
        snprintf(buf, n, "unknown unit '%.*s'; did you mean '%s'?", w, s, hint);
    else
        snprintf(buf, n, "unknown unit '%.*s'", w, s);
    return buf;
}

char *unit_unknown_message(const char *name, char *buf, size_t n)
{
    return unknown_message(name, strlen(name), buf, n);
}

/* }==== */

/* {==== values ==== */

UnitValue unit_mul(UnitValue a, UnitValue b)
{
    UnitValue v = {a.factor * b.factor, udim_mul(a.dim, b.dim), a.angle || b.angle};
    return v;
}

UnitValue unit_div(UnitValue a, UnitValue b)
{
    UnitValue v = {a.factor / b.factor, udim_div(a.dim, b.dim), a.angle || b.angle};
    return v;
}

UnitValue unit_pow(UnitValue a, int num, int den)
{
    double e = den == 1 ? (double)num : (double)num / den;
    UnitValue v = {pow(a.factor, e), udim_pow(a.dim, num, den), a.angle};
    return v;
}

/* }==== */

/* {==== parser (9.2) ==== */

enum {
    MAX_EXP = 1000,                    /* bound on every exponent's numerator and denominator */
    MAX_DEPTH = 32                     /* bound on parenthesis nesting */
};

typedef enum { P_OK, P_MALFORMED, P_UNKNOWN, P_COMPLEX } PStatus;

typedef struct Parser {
    const char *p;                     /* next character */
    int depth;                         /* open parentheses */
    PStatus status;                    /* first failure */
    const char *bad;                   /* P_UNKNOWN: the unknown name ... */
    size_t badlen;                     /* ... and its length */
} Parser;

static void skip_blanks(Parser *ps)
{
    while (*ps->p == ' ' || *ps->p == '\t') ps->p++;
}

/* Consume c (after blanks) if it is next. */
static int accept(Parser *ps, char c)
{
    skip_blanks(ps);
    if (*ps->p != c) return 0;
    ps->p++;
    return 1;
}

static int fail(Parser *ps, PStatus st)
{
    if (ps->status == P_OK) ps->status = st;
    return 0;
}

static int in_range(Parser *ps, const UnitValue *v)
{
    for (int i = 0; i < UD_N; i++)
        if (abs(v->dim.num[i]) > MAX_EXP || v->dim.den[i] > MAX_EXP) return fail(ps, P_COMPLEX);
    return 1;
}

/* digits, at most MAX_EXP */
static int parse_digits(Parser *ps, int *out)
{
    long v = 0;
    skip_blanks(ps);
    if (!isdigit((unsigned char)*ps->p)) return fail(ps, P_MALFORMED);
    while (isdigit((unsigned char)*ps->p)) {
        v = v * 10 + (*ps->p++ - '0');
        if (v > MAX_EXP) return fail(ps, P_COMPLEX);
    }
    *out = (int)v;
    return 1;
}

/* uexp = [ '-' ] digits | '(' [ '-' ] digits [ '/' digits ] ')' */
static int parse_exp(Parser *ps, int *num, int *den)
{
    int paren = accept(ps, '('), neg = accept(ps, '-');
    *den = 1;
    if (!parse_digits(ps, num)) return 0;
    if (paren) {
        if (accept(ps, '/') && (!parse_digits(ps, den) || *den == 0)) return fail(ps, P_MALFORMED);
        if (!accept(ps, ')')) return fail(ps, P_MALFORMED);
    }
    if (neg) *num = -*num;
    return 1;
}

static int parse_unit(Parser *ps, UnitValue *out);

/* uatom = unitname | '1' | '(' unit ')' */
static int parse_atom(Parser *ps, UnitValue *out)
{
    skip_blanks(ps);
    const char *s = ps->p;
    if (isalpha((unsigned char)*s)) {
        while (isalnum((unsigned char)*ps->p) || *ps->p == '_') ps->p++;
        const UnitDef *u = find(s, (size_t)(ps->p - s));
        if (!u) {
            if (ps->status == P_OK) { ps->bad = s; ps->badlen = (size_t)(ps->p - s); }
            return fail(ps, P_UNKNOWN);
        }
        *out = value_of(u);
        return 1;
    }
    if (*s == '1' && !isdigit((unsigned char)s[1])) {
        ps->p++;
        out->factor = 1;
        out->dim = udim_none();
        out->angle = 0;
        return 1;
    }
    if (accept(ps, '(')) {
        if (++ps->depth > MAX_DEPTH) return fail(ps, P_COMPLEX);
        if (!parse_unit(ps, out)) return 0;
        ps->depth--;
        return accept(ps, ')') ? 1 : fail(ps, P_MALFORMED);
    }
    return fail(ps, P_MALFORMED);
}

/* uterm = uatom [ '^' uexp ] */
static int parse_term(Parser *ps, UnitValue *out)
{
    int num, den;
    if (!parse_atom(ps, out)) return 0;
    if (!accept(ps, '^')) return 1;
    if (!parse_exp(ps, &num, &den)) return 0;
    *out = unit_pow(*out, num, den);
    return in_range(ps, out);
}

/* unit = uterm { ( '*' | '/' ) uterm }, left-associative */
static int parse_unit(Parser *ps, UnitValue *out)
{
    UnitValue rhs;
    if (!parse_term(ps, out)) return 0;
    for (;;) {
        int mul = accept(ps, '*');
        if (!mul && !accept(ps, '/')) return 1;
        if (!parse_term(ps, &rhs)) return 0;
        *out = mul ? unit_mul(*out, rhs) : unit_div(*out, rhs);
        if (!in_range(ps, out)) return 0;
    }
}

int unit_parse(const char *text, UnitValue *out, char *err, size_t errlen)
{
    Parser ps = {text, 0, P_OK, NULL, 0};
    UnitValue v;
    int ok = parse_unit(&ps, &v);

    if (ok) {
        skip_blanks(&ps);
        if (*ps.p != '\0') ok = fail(&ps, P_MALFORMED);
        else if (!(v.factor > 0 && isfinite(v.factor))) ok = fail(&ps, P_COMPLEX);
    }
    if (ok) {
        *out = v;
        return 1;
    }

    /* the text without surrounding blanks, for the message */
    const char *b = text, *e = text + strlen(text);
    while (*b == ' ' || *b == '\t') b++;
    while (e > b && (e[-1] == ' ' || e[-1] == '\t')) e--;
    int w = e - b > 200 ? 200 : (int)(e - b);

    if (errlen == 0) return 0;
    switch (ps.status) {
    case P_UNKNOWN:
        unknown_message(ps.bad, ps.badlen, err, errlen);
        break;
    case P_COMPLEX:
        snprintf(err, errlen, "unit '%.*s' is out of range", w, b);
        break;
    case P_OK:
    case P_MALFORMED:
        snprintf(err, errlen, "malformed unit '%.*s'", w, b);
        break;
    }
    return 0;
}

/* }==== */
