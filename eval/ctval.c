/* eval/ctval.c - values at compile time (language.md 7.7, "Values at compile time"): one rule for
 * EvaluateToNumber and EvaluateAtInput outside Input items, Input( x ), the numeric Solve and
 * every command that needs numbers when mgc runs.  A constant has the value of its last Input
 * item given so far, else of its declaration (or of its expression); a state the value of its
 * last Input item; t is tInitial; every definition is applied first, so dependent quantities,
 * rotation matrices, positions and velocities take their initial values.  The names whose
 * values were used are remembered with what they define (Ent.ct), and mgc warns when that
 * reaches the generated program, whose --set cannot change it. */
#include "ctval.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dims.h"
#include "lower.h"
#include "symtab.h"

typedef struct CtVal { Sym *s; double v; int set; } CtVal;

struct CtEnv {
    Eval *ev;
    int before;                 /* Input items 0 .. before-1 count */
    CtVal *v;                   /* the symbols looked up, and those ct_set gave */
    int n, cap;
    const char *missing;
    PtrVec srcs;                /* constants and states whose values were used */
};

CtEnv *ct_begin(Eval *ev)
{
    CtEnv *c = xcalloc(1, sizeof *c);
    c->ev = ev;
    c->before = ev->ct_limited ? ev->ct_before : ev->inputs.n;
    return c;
}

static CtVal *slot(CtEnv *c, Sym *s)
{
    for (int i = 0; i < c->n; i++)
        if (c->v[i].s == s)
            return &c->v[i];
    return NULL;
}

static void put(CtEnv *c, Sym *s, double v, int set)
{
    CtVal *k = slot(c, s);
    if (!k) {
        if (c->n == c->cap) {
            c->cap = c->cap ? 2 * c->cap : 16;
            c->v = xrealloc(c->v, (size_t)c->cap * sizeof *c->v);
        }
        k = &c->v[c->n++];
    }
    *k = (CtVal){s, v, set};
}

void ct_set(CtEnv *c, Sym *s, double v) { put(c, s, v, 1); }

const char *ct_missing(const CtEnv *c) { return c->missing; }

static void add_src(PtrVec *srcs, Sym *s)
{
    for (int i = 0; i < srcs->n; i++)
        if (srcs->v[i] == s)
            return;
    vec_push(srcs, s);
}

void ct_end(CtEnv *c, int log)
{
    if (log)
        for (int i = 0; i < c->srcs.n; i++)
            add_src(&c->ev->ct_srcs, c->srcs.v[i]);
    free(c->v);
    free(c);
}

Ex *ct_expand(Eval *ev, Ex *e)
{
    int was = ev_prescribed_open(ev, 1);        /* SetDt's definitions too (6.1) */
    for (int guard = 0; guard < 64; guard++) {
        Ex *x = ev_apply_defs(ev, ex_explicit(e));
        if (x == e)
            break;
        e = x;
    }
    ev_prescribed_open(ev, was);
    return e;
}

/* ---- the Input items given so far ---- */

/* does Input item it give a value to e^(k) (t: tInitial)? */
static int item_gives(Eval *ev, AstItem *it, Ent *e, int k, int is_t)
{
    Ast *t = it->target;
    int marks = t->kind == AST_MARK ? t->marks : 0;
    Ast *n = t->kind == AST_MARK ? t->a : t;
    if (n->kind != AST_NAME || n->suffix || !it->value || marks != k)
        return 0;
    if (is_t)
        return name_eq(n->text, "tInitial");
    return ev_lookup(ev, n->text) == e;
}

/* the value of Input item idx, in SI units, from the items before it; 0 when it has none */
static int item_value(Eval *ev, int idx, double *out)
{
    InputItem *in = ev->inputs.v[idx];
    if (in->ct) {
        *out = in->ct_value;
        return in->ct > 0;
    }
    in->ct = -1;                        /* an item that reads itself has no value */
    AstItem *it = in->item;
    int lim = ev->ct_limited, before = ev->ct_before, muted = diag_muted(), nsrc = ev->ct_srcs.n;
    ev->ct_limited = 1;
    ev->ct_before = idx;
    diag_mute(1);                       /* its errors are reported at the ODE statement */
    LowerCtx lc = {0};
    lc.quiet_unknown = 1;
    Ex *v = ev_lower(ev, it->value, &lc);
    UnitValue u;
    double f = 1, x = 0;
    if (v && it->unit)
        v = ev_unit(ev, it->unit, &u) ? (f = u.factor, v) : NULL;
    int ok = 0;
    if (v) {
        CtEnv *c = ct_begin(ev);
        ok = ct_eval(c, v, &x);
        ct_end(c, 0);
    }
    diag_mute(muted);
    ev->ct_limited = lim;
    ev->ct_before = before;
    ev->ct_srcs.n = nsrc;               /* an Input value is no source of the warning */
    if (ok && isfinite(x * f)) {
        in->ct = 1;
        in->ct_value = x * f;
    }
    *out = in->ct_value;
    return in->ct > 0;
}

/* the last Input item before c->before that gives e^(k) a value: 1 and its value, 0 when there
 * is none, -1 when it has no value */
static int input_value(CtEnv *c, Ent *e, int k, int is_t, double *out)
{
    Eval *ev = c->ev;
    for (int i = c->before - 1; i >= 0; i--) {
        InputItem *in = ev->inputs.v[i];
        if (item_gives(ev, in->item, e, k, is_t))
            return item_value(ev, i, out) ? 1 : -1;
    }
    return 0;
}

static double sym_value(Sym *s, void *ctx);

/* the value of s as it stands; NAN (and c->missing) when it has none */
static double lookup(CtEnv *c, Sym *s)
{
    Ent *e = s->user;
    double v;
    int r;
    switch (s->kind) {
    case SYM_PI: return 3.14159265358979323846;
    case SYM_T: return input_value(c, NULL, 0, 1, &v) > 0 ? v : 0;
    case SYM_CONST:
        if (!e)
            break;
        add_src(&c->srcs, s);
        if ((r = input_value(c, e, 0, 0, &v)) != 0)
            return r > 0 ? v : NAN;
        if (e->decl_kept ? e->decl_has : e->has_value)
            return e->decl_kept ? e->decl_value : e->value;
        if (e->cdef)
            return ex_eval(ct_expand(c->ev, e->cdef), sym_value, c);
        break;
    case SYM_VAR:
        if (!e)
            break;
        add_src(&c->srcs, s);
        if ((r = input_value(c, e, s->order, 0, &v)) > 0)
            return v;
        break;
    case SYM_NAME:
        if (s->def)
            return ex_eval(ct_expand(c->ev, s->def), sym_value, c);
        break;
    case SYM_SPEC:
        break;
    }
    return NAN;
}

static double sym_value(Sym *s, void *ctx)
{
    CtEnv *c = ctx;
    CtVal *k = slot(c, s);
    if (k)
        return k->v;
    double v = lookup(c, s);
    if (isnan(v) && !c->missing)
        c->missing = s->name;
    put(c, s, v, 0);
    return v;
}

int ct_eval(CtEnv *c, Ex *e, double *out) { return ct_eval_expanded(c, ct_expand(c->ev, e), out); }

int ct_eval_expanded(CtEnv *c, Ex *e, double *out)
{
    const char *before = c->missing;
    c->missing = NULL;
    double v = ex_eval(e, sym_value, c);
    const char *m = c->missing;
    if (!m)
        c->missing = before;
    if (m)
        return 0;
    *out = v;
    return 1;
}

int ct_number(Eval *ev, Ex *e, double *out, const char **missing)
{
    CtEnv *c = ct_begin(ev);
    int ok = ct_eval(c, e, out);
    if (missing)
        *missing = ct_missing(c);
    ct_end(c, ok);
    return ok;
}

/* ---- EvaluateAtInput( expr, x = v [unit], ... ) ---- */

typedef struct Listed { int n; Sym **s; Ex **v; } Listed;

static Ex *listed_map(Sym *s, void *ctx)
{
    Listed *l = ctx;
    for (int i = 0; i < l->n; i++)
        if (l->s[i] == s)
            return l->v[i];
    return NULL;
}

/* the symbol a listed name stands for: a constant, a variable's or specified's derivative, or
 * an assigned name; NULL after the error */
static Sym *listed_sym(Eval *ev, Ast *t, const char *cmd, LowerCtx *lc)
{
    int marks = t->kind == AST_MARK ? t->marks : 0;
    Ast *n = t->kind == AST_MARK ? t->a : t;
    Ent *e = n->kind == AST_NAME && !n->suffix ? ev_lookup(ev, n->text) : NULL;
    if (e && e->kind == E_FAILED) {
        lc->failed = 1;
        return NULL;
    }
    if (e && (e->kind == E_VAR || e->kind == E_SPEC) && marks <= e->order)
        return ev_deriv_sym(e, marks);
    if (e && (e->kind == E_CONST || e->kind == E_NAME) && !marks)
        return e->d[0];
    if (n->kind == AST_NAME && !e)
        diag_error(n->loc, "'%s' is not declared", n->text);
    else
        diag_error(t->loc, "%s can give a value to a constant, a variable, a specified quantity or an assigned name, "
                   "not '%s'", cmd, ast_source_text(t->loc));
    lc->failed = 1;
    return NULL;
}

Ex *ct_listed(Eval *ev, Ast *call, int first, Ex *e, LowerCtx *lc)
{
    int n = call->nargs - first;
    if (n <= 0)
        return ct_expand(ev, e);
    Listed l = {0, arena_alloc((size_t)n * sizeof(Sym *)), arena_alloc((size_t)n * sizeof(Ex *))};
    for (int i = first; i < call->nargs; i++) {
        Ast *g = call->args[i];
        if (g->kind != AST_EQ || g->op != '=') {
            diag_error(g->loc, "%s expects 'name = value' after the expression", call->text);
            lc->failed = 1;
            return NULL;
        }
        Sym *s = listed_sym(ev, g->a, call->text, lc);
        if (!s)
            return NULL;
        Ast *va = g->b->kind == AST_UNIT ? g->b->a : g->b;
        Ex *v = ev_lower(ev, va, lc);
        UnitValue u;
        double f = 1, x;
        const char *missing;
        if (!v)
            return NULL;
        if (g->b->kind == AST_UNIT) {
            if (!ev_unit(ev, g->b->unit, &u)) {
                lc->failed = 1;
                return NULL;
            }
            f = u.factor;
        }
        if (!ct_number(ev, ex_subst(v, listed_map, &l), &x, &missing)) {
            diag_error(va->loc, "'%s' has no value; %s needs a number", missing, call->text);
            lc->failed = 1;
            return NULL;
        }
        l.s[l.n] = s;
        l.v[l.n++] = ex_float(x * f, NULL);
    }
    /* the names first (an assigned name is expanded below), then what definitions bring in */
    return ex_subst(ct_expand(ev, ex_subst(e, listed_map, &l)), listed_map, &l);
}

/* ---- the warning (7.7) ---- */

void ct_warn_srcs(Eval *ev, const PtrVec *srcs, const char *name, Loc loc)
{
    (void)ev;
    if (!srcs || !srcs->n)
        return;
    char *list = "";
    for (int i = 0; i < srcs->n; i++)
        list = arena_printf("%s%s'%s'", list, i ? ", " : "", ((Sym *)srcs->v[i])->name);
    diag_warning(loc, "'%s' is computed at compile time from the value%s of %s; --set of %s will not change it", name,
                 srcs->n == 1 ? "" : "s", list, srcs->n == 1 ? "it" : "them");
}

void ct_warn(Eval *ev, Ent *e, const char *name)
{
    if (!e || !e->ct || e->ct_warned)
        return;
    e->ct_warned = 1;
    ct_warn_srcs(ev, e->ct, name, e->ct_loc);
}
