/* eval/dims.c - dimensional consistency (language.md 9.6).
 *
 * While the statements run, eval records the places a check belongs to:
 * every sum written in the script, both sides of a definition or equation,
 * and the quantities whose dimension is fixed (masses, forces, angles).
 * After the whole file has been read (so that Input units at the end count),
 * dims_check() works out the dimension of each recorded value from the unit
 * sources and reports the mismatches, deferred so that they come after all
 * other diagnostics, in line order.  A name with no unit source has an
 * unknown dimension and is never checked. */
#include "dims.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct Dim { int known; int any; UDim d; } Dim;   /* any: the literal 0 */

typedef enum SiteKind { S_SUM, S_DEF, S_EQ, S_KIND, S_UNIT, S_ANGLE, S_SAME, S_POW, S_EXPECT } SiteKind;

typedef struct Site {
    SiteKind kind;
    Loc loc;
    Ast *node;                  /* S_SUM: the outermost BIN node of a chain of + and - */
    Ast **terms;                /* S_SUM: its k terms, left to right, and their values */
    Val **vals;
    Val *a, *b;
    Ent *e;                     /* S_DEF: x^(k) = b; S_UNIT: the name */
    int k;
    UDim want;                  /* S_KIND, S_UNIT */
    const char *what;           /* S_KIND: "a mass"; S_UNIT: the unit text */
    const char *name;           /* S_UNIT: the quantity's name; S_EXPECT: " for 'k'" or "" */
    const char *desc;           /* S_EXPECT: "a stiffness" */
    int fixed;                  /* S_EXPECT: the argument's dimension is got, not a's */
    UDim got;
} Site;

static PtrVec sites;
static UnitsMode mode;
static int reported;
static int unchecked;           /* a script without units (9.6): the first place only, for the note */
static Loc first_unchecked;
static int any_unchecked;

void dims_reset(UnitsMode m, int no_units)
{
    sites = (PtrVec){0};
    mode = m;
    reported = 0;
    unchecked = no_units;
    any_unchecked = 0;
}

static Site *site(SiteKind k, Loc loc)
{
    Site *s = arena_alloc(sizeof *s);
    s->kind = k;
    s->loc = loc;
    vec_push(&sites, s);
    return s;
}

void dims_sum(Ast *node, int n, Ast **terms, Val **vals)
{
    if (mode == UNITS_OFF)
        return;
    for (int i = sites.n - 1; i >= 0 && i >= sites.n - 64; i--)
        if (((Site *)sites.v[i])->node == node)
            return;
    Site *s = site(S_SUM, node->loc);
    s->node = node;
    s->k = n;
    s->terms = terms;
    s->vals = vals;
}

void dims_def(Loc loc, Ent *e, int k, Val *v)
{
    if (mode == UNITS_OFF)
        return;
    Site *s = site(S_DEF, loc);
    s->e = e;
    s->k = k;
    s->b = v;
}

void dims_eq(Loc loc, Val *l, Val *r)
{
    if (mode == UNITS_OFF)
        return;
    Site *s = site(S_EQ, loc);
    s->a = l;
    s->b = r;
}

void dims_kind(Loc loc, Val *v, UDim want, const char *what)
{
    if (mode == UNITS_OFF)
        return;
    Site *s = site(S_KIND, loc);
    s->a = v;
    s->want = want;
    s->what = what;
}

void dims_unit(Loc loc, Val *v, UDim want, const char *unit, const char *name)
{
    if (mode == UNITS_OFF)
        return;
    Site *s = site(S_UNIT, loc);
    s->a = v;
    s->want = want;
    s->what = unit;
    s->name = name;
}

/* an angle (Rotate*) must be dimensionless */
void dims_angle(Loc loc, Val *v, const char *text)
{
    if (mode == UNITS_OFF)
        return;
    Site *s = site(S_ANGLE, loc);
    s->a = v;
    s->what = text;
}

/* the arguments of atan2, min and max have one dimension */
void dims_same(Loc loc, const char *fn, Val *a, const char *ta, Val *b, const char *tb)
{
    if (mode == UNITS_OFF)
        return;
    Site *s = site(S_SAME, loc);
    s->what = fn;
    s->a = a;
    s->b = b;
    s->name = arena_printf("%s\t%s", ta, tb);
}

/* a command argument or Input parameter with its proper dimension (language.md 9.6):
 * `AddForceSpring expects a stiffness (kg/s^2) for 'k', not kg*m/s^2`; v NULL: the
 * dimension is got (a unit written in the script) */
void dims_expect(Loc loc, Val *v, const UDim *got, UDim want, const char *who, const char *desc, const char *arg)
{
    if (mode == UNITS_OFF || (!v && !got))
        return;
    Site *s = site(S_EXPECT, loc);
    s->a = v;
    if (!v) {
        s->fixed = 1;
        s->got = *got;
    }
    s->want = want;
    s->what = who;
    s->desc = desc;
    s->name = arg ? arena_printf(" for '%s'", arg) : "";
}

/* base ^ exponent: with a dimensioned base the exponent must be a number */
void dims_pow(Loc loc, Val *base, Val *exp, const char *text)
{
    if (mode == UNITS_OFF)
        return;
    Site *s = site(S_POW, loc);
    s->a = base;
    s->b = exp;
    s->what = text;
}

/* ---- the dimension of an expression ---- */

static Dim unknown(void) { return (Dim){0, 0, udim_none()}; }
static Dim known(UDim d) { return (Dim){1, 0, d}; }

static Dim ex_dim(Ex *e, int depth);

static Dim sym_dim(Sym *s, int depth)
{
    Ent *e = s->user;
    switch (s->kind) {
    case SYM_T: return known(udim_base(UD_T));
    case SYM_PI: return known(udim_none());
    case SYM_CONST:
        if (e && e->dim_known)
            return known(e->dim);
        if (e && e->cdef)
            return ex_dim(e->cdef, depth + 1);
        return unknown();
    case SYM_VAR:
        if (e && e->dim_known)
            return known(udim_div(e->dim, udim_pow(udim_base(UD_T), s->order, 1)));
        return unknown();
    case SYM_SPEC:
        if (e && e->def[0]) {
            Dim d = ex_dim(e->def[0], depth + 1);
            if (d.known)
                d.d = udim_div(d.d, udim_pow(udim_base(UD_T), s->order, 1));
            return d;
        }
        return unknown();
    case SYM_NAME:
        return s->def ? ex_dim(s->def, depth + 1) : unknown();
    }
    return unknown();
}

static Dim ex_dim(Ex *e, int depth)
{
    if (depth > 200)
        return unknown();
    switch (e->kind) {
    case EX_NUM:
        return num_is_zero(e->u.num) ? (Dim){1, 1, udim_none()} : known(udim_none());
    case EX_SYM:
        return sym_dim(e->u.sym, depth);
    case EX_ADD: {
        Dim r = num_is_zero(e->u.add.coef) ? (Dim){1, 1, udim_none()} : known(udim_none());
        for (int i = 0; i < e->u.add.n; i++) {
            Dim d = ex_dim(e->u.add.terms[i], depth + 1);
            if (!d.known)
                return unknown();
            if (r.any)
                r = d;
            else if (!d.any && !udim_eq(r.d, d.d))
                return unknown();          /* reported where it was written, if it was */
        }
        return r;
    }
    case EX_MUL: {
        Dim r = known(udim_none());
        int zero = 0;
        for (int i = 0; i < e->u.mul.n; i++) {
            Dim d = ex_dim(e->u.mul.bases[i], depth + 1);
            if (!d.known)
                return unknown();
            if (d.any) {
                /* a factor that is 0 (a name defined as 0, a matrix entry that simplified to
                 * 0): the product is 0, which fits every dimension (9.6) */
                zero = 1;
                continue;
            }
            Num k = e->u.mul.exps[i];
            if (k.flt) {
                if (!udim_is_none(d.d))
                    return unknown();
                continue;
            }
            if (k.p > 10000 || k.p < -10000 || k.q > 10000)
                return unknown();
            r.d = udim_mul(r.d, udim_pow(d.d, (int)k.p, (int)k.q));
        }
        return zero ? (Dim){1, 1, udim_none()} : r;
    }
    case EX_POW: {
        Dim b = ex_dim(e->u.pow.base, depth + 1);
        if (b.known && b.any)
            return b;               /* a power of 0 */
        if (b.known && udim_is_none(b.d))
            return known(udim_none());
        return unknown();
    }
    case EX_FN:
        switch (e->u.fn.fn) {
        case FN_ABS: case FN_FLOOR: case FN_CEIL: case FN_ROUND: case FN_INT: case FN_MIN: case FN_MAX:
            return ex_dim(e->u.fn.args[0], depth + 1);
        case FN_SIN: case FN_COS: case FN_TAN: case FN_ASIN: case FN_ACOS: case FN_ATAN: case FN_ATAN2:
        case FN_SINH: case FN_COSH: case FN_TANH: case FN_EXP: case FN_LOG: case FN_LOG10: case FN_SIGN:
        case FN_COUNT:
            return known(udim_none());
        }
    }
    return unknown();
}

/* the dimension of a value: a scalar, or the common dimension of a vector's measures */
static Dim val_dim(Val *v)
{
    if (!v)
        return unknown();
    if (v->kind == V_SCALAR)
        return ex_dim(v->s, 0);
    if (v->kind == V_VECTOR) {
        if (v->v->n == 0)
            return (Dim){1, 1, udim_none()};
        Dim r = {1, 1, udim_none()};
        for (int i = 0; i < v->v->n; i++) {
            Dim d = ex_dim(v->v->t[i].c, 0);
            if (!d.known)
                return unknown();
            if (r.any)
                r = d;
            else if (!d.any && !udim_eq(r.d, d.d))
                return unknown();
        }
        return r;
    }
    if (v->kind == V_DYADIC && v->d->n) {
        Dim r = ex_dim(v->d->t[0].c, 0);
        for (int i = 1; i < v->d->n && r.known; i++) {
            Dim d = ex_dim(v->d->t[i].c, 0);
            if (!d.known || (!d.any && !r.any && !udim_eq(r.d, d.d)))
                return unknown();
            if (r.any)
                r = d;
        }
        return r;
    }
    return unknown();
}

static const char *dstr(UDim d)
{
    char buf[128];
    return arena_strdup(udim_str(d, buf, sizeof buf));
}

static void report(Loc loc, const char *fmt, ...) MG_PRINTF(2, 3);
static void report(Loc loc, const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    if (unchecked) {
        if (!any_unchecked || loc.off < first_unchecked.off)
            first_unchecked = loc;
        any_unchecked = 1;
        return;
    }
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    diag_defer(loc, mode == UNITS_WARN, "%s", msg);
    reported++;
}

void dims_report(Loc loc, const char *fmt, ...)
{
    char msg[1024];
    if (mode == UNITS_OFF)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    report(loc, "%s", msg);
}

static void check_sum(Site *s)
{
    int ref = -1;
    Dim r = {0};
    for (int t = 0; t < s->k; t++) {
        Dim d = val_dim(s->vals[t]);
        if (!d.known || d.any)
            continue;
        if (ref < 0) {
            ref = t;
            r = d;
            continue;
        }
        if (!udim_eq(r.d, d.d)) {
            report(s->terms[0]->loc, "dimension mismatch in a sum: '%s' is %s, '%s' is %s",
                   ast_source_text(s->terms[ref]->loc), dstr(r.d), ast_source_text(s->terms[t]->loc), dstr(d.d));
            return;
        }
    }
}

void dims_check(Eval *ev)
{
    (void)ev;
    if (mode == UNITS_OFF)
        return;
    for (int i = 0; i < sites.n; i++) {
        Site *s = sites.v[i];
        switch (s->kind) {
        case S_SUM:
            check_sum(s);
            break;
        case S_DEF: {
            Ent *e = s->e;
            if (!e->dim_known)
                break;
            UDim want = udim_div(e->dim, udim_pow(udim_base(UD_T), s->k, 1));
            Dim d = val_dim(s->b);
            if (d.known && !d.any && !udim_eq(want, d.d))
                report(s->loc, "dimension mismatch: left side is %s, right side is %s", dstr(want), dstr(d.d));
            break;
        }
        case S_EQ: {
            Dim l = val_dim(s->a), r = val_dim(s->b);
            if (l.known && r.known && !l.any && !r.any && !udim_eq(l.d, r.d))
                report(s->loc, "dimension mismatch: left side is %s, right side is %s", dstr(l.d), dstr(r.d));
            break;
        }
        case S_KIND: {
            Dim d = val_dim(s->a);
            if (d.known && !d.any && !udim_eq(d.d, s->want))
                report(s->loc, "%s must be %s, not %s", s->what, udim_is_none(s->want) ? "dimensionless" : dstr(s->want), dstr(d.d));
            break;
        }
        case S_EXPECT: {
            Dim d = s->fixed ? known(s->got) : val_dim(s->a);
            if (d.known && !d.any && !udim_eq(d.d, s->want))
                report(s->loc, "%s expects %s (%s)%s, not %s", s->what, s->desc, dstr(s->want), s->name, dstr(d.d));
            break;
        }
        case S_ANGLE: {
            Dim d = val_dim(s->a);
            if (d.known && !d.any && !udim_is_none(d.d))
                report(s->loc, "angle '%s' has dimension %s; an angle must be dimensionless", s->what, dstr(d.d));
            break;
        }
        case S_SAME: {
            Dim a = val_dim(s->a), b = val_dim(s->b);
            const char *tab = strchr(s->name, '\t');
            if (a.known && b.known && !a.any && !b.any && !udim_eq(a.d, b.d))
                report(s->loc, "the arguments of %s must have one dimension: '%.*s' is %s, '%s' is %s", s->what,
                       (int)(tab - s->name), s->name, dstr(a.d), tab + 1, dstr(b.d));
            break;
        }
        case S_POW: {
            Dim b = val_dim(s->a);
            if (b.known && !b.any && !udim_is_none(b.d) && s->b->kind == V_SCALAR && s->b->s->kind != EX_NUM)
                report(s->loc, "the exponent of a base with dimension %s must be a number: '%s'", dstr(b.d), s->what);
            break;
        }
        case S_UNIT: {
            Dim d = val_dim(s->a);
            if (d.known && !d.any && !udim_eq(d.d, s->want))
                report(s->loc, "unit '%s' does not match the dimension of '%s' (%s)", s->what, s->name, dstr(d.d));
            break;
        }
        }
    }
    if (any_unchecked)
        diag_note(first_unchecked, "this script gives no units, so its dimensions are not checked");
}

/* the SI string of a value's dimension, "UNITS" when unknown (Output headers) */
const char *dims_header(Val *v)
{
    Dim d = val_dim(v);
    if (!d.known || d.any)
        return d.any ? "noUnits" : "UNITS";
    return dstr(d.d);
}

int dims_reported(void) { return reported; }

UDim dims_of(int mass, int length, int time)
{
    UDim d = udim_none();
    d = udim_mul(d, udim_pow(udim_base(UD_M), mass, 1));
    d = udim_mul(d, udim_pow(udim_base(UD_L), length, 1));
    return udim_mul(d, udim_pow(udim_base(UD_T), time, 1));
}

/* an AST unit (language.md 9.2) as a factor and a dimension */
int ev_unit(Eval *ev, AstUnit *u, UnitValue *out)
{
    (void)ev;
    switch (u->kind) {
    case UN_NAME: {
        if (unit_lookup(u->name, out))
            return 1;
        char msg[256];
        diag_error(u->loc, "%s", unit_unknown_message(u->name, msg, sizeof msg));
        return 0;
    }
    case UN_ONE:
        if (strcmp(u->name, "1") != 0) {
            diag_error(u->loc, "a unit must start with a unit name or 1");
            return 0;
        }
        return unit_parse("1", out, NULL, 0);
    case UN_MUL:
    case UN_DIV: {
        UnitValue a, b;
        if (!ev_unit(ev, u->a, &a) || !ev_unit(ev, u->b, &b))
            return 0;
        *out = u->kind == UN_MUL ? unit_mul(a, b) : unit_div(a, b);
        return 1;
    }
    case UN_POW: {
        UnitValue a;
        if (!ev_unit(ev, u->a, &a))
            return 0;
        if (u->den <= 0 || u->den > 1000 || u->num < -1000 || u->num > 1000) {
            diag_error(u->loc, "malformed unit exponent");
            return 0;
        }
        *out = unit_pow(a, u->num, u->den);
        return 1;
    }
    }
    unreachable();
}
