/* eval/lower.c - syntax tree to symbolic expressions: names resolved,
 * definitions substituted (language.md 1.4), built-in functions (section 8),
 * and the symbolic commands that are expressions (D, Dt, Explicit, ...). */
#include "cmd.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The next derivative of a variable's or specified's symbol (for Dt). */
Sym *ev_deriv_sym(Ent *e, int k)
{
    if (k > MAX_ORDER)
        k = MAX_ORDER;
    if (!e->d[k]) {
        char *name = arena_alloc(strlen(e->name) + (size_t)k + 1);
        strcpy(name, e->name);
        memset(name + strlen(e->name), '\'', (size_t)k);
        Sym *s = sym_new(name, e->kind == E_SPEC ? SYM_SPEC : SYM_VAR, k, e->d[0]);
        s->user = e;
        e->d[k] = s;
        if (k > 0 && e->d[k - 1])
            e->d[k - 1]->deriv = s;
    }
    return e->d[k];
}

/* substitute every current definition of a derivative (and of dependent
 * variables and specified quantities), recursively */
static Ex *defs_map(Sym *s, void *ctx)
{
    Eval *ev = ctx;
    if (s->kind != SYM_VAR && s->kind != SYM_SPEC)
        return NULL;
    Ent *e = s->user;
    if (!e || s->order > MAX_ORDER)
        return NULL;
    if (e->def[s->order])
        return ev_apply_defs(ev, e->def[s->order]);
    /* a derivative above a defined one: differentiate the definition */
    for (int k = s->order - 1; k >= 0; k--)
        if (e->def[k]) {
            Ex *d = e->def[k];
            for (int j = k; j < s->order; j++)
                d = ex_dt(ev_apply_defs(ev, d));
            return ev_apply_defs(ev, d);
        }
    return NULL;
}

Ex *ev_apply_defs(Eval *ev, Ex *e)
{
    return ex_subst_defs(e, defs_map, ev);      /* memo valid until a definition changes */
}

/* values of constants with numbers, for constant expressions */
typedef struct NumCtx { const char *missing; } NumCtx;

static double const_value(Sym *s, void *ctx)
{
    NumCtx *nc = ctx;
    Ent *e = s->user;
    if (s->kind == SYM_PI)
        return 3.14159265358979323846;
    if (s->kind == SYM_CONST && e && e->has_value)
        return e->value;
    if (s->kind == SYM_CONST && e && e->cdef)
        return ex_eval(e->cdef, const_value, ctx);
    if (!nc->missing)
        nc->missing = s->name;
    return NAN;
}

int ev_numeric(Eval *ev, Ex *e, double *out, const char **missing)
{
    (void)ev;
    NumCtx nc = {NULL};
    double v = ex_eval(ex_explicit(e), const_value, &nc);
    if (missing)
        *missing = nc.missing;
    if (nc.missing)
        return 0;
    *out = v;
    return 1;
}

/* is e free of everything but numbers and pi? */
static int is_literal(Ex *e)
{
    switch (e->kind) {
    case EX_NUM: return 1;
    case EX_SYM: return e->u.sym->kind == SYM_PI;
    case EX_ADD:
        for (int i = 0; i < e->u.add.n; i++)
            if (!is_literal(e->u.add.terms[i]))
                return 0;
        return 1;
    case EX_MUL:
        for (int i = 0; i < e->u.mul.n; i++)
            if (!is_literal(e->u.mul.bases[i]))
                return 0;
        return 1;
    case EX_POW: return is_literal(e->u.pow.base) && is_literal(e->u.pow.exp);
    case EX_FN:
        for (int i = 0; i < e->u.fn.n; i++)
            if (!is_literal(e->u.fn.args[i]))
                return 0;
        return 1;
    }
    return 0;
}

Ex *ev_lower_number(Ast *a)
{
    const char *t = a->text;
    if (!strpbrk(t, ".eE") && strlen(t) <= 18) {
        long long v = 0;
        for (const char *p = t; *p; p++)
            v = v * 10 + (*p - '0');
        return ex_int(v);
    }
    if (!strpbrk(t, ".eE")) {
        /* an integer literal too long for 64 bits */
        return NULL;
    }
    return ex_float(a->num, t);
}

static int arity_error(const char *name, int want, int got, Loc loc)
{
    diag_error(loc, "%s expects %d argument%s, got %d", name, want, want == 1 ? "" : "s", got);
    return 0;
}

typedef struct OneSub { Sym *s; Ex *v; } OneSub;
static Ex *one_map(Sym *s, void *ctx)
{
    OneSub *o = ctx;
    return s == o->s ? o->v : NULL;
}

Ex *ev_subst_one(Ex *e, Sym *s, Ex *v)
{
    OneSub o = {s, v};
    return ex_subst(e, one_map, &o);
}

int ev_const_sign(Ex *e)
{
    if (e->kind != EX_SYM || e->u.sym->kind != SYM_CONST || !e->u.sym->user)
        return 0;
    const Ent *c = e->u.sym->user;
    return c->kind != E_CONST ? 0 : c->sign == '+' ? 1 : c->sign == '-' ? -1 : 0;
}

/* A call of a name that is no function: a LATER one, or an unknown one with the did-you-mean
 * hint among the math functions, the statements, the settings and the functions.  Reported
 * before anything about its arguments, which are not evaluated (language.md, "Diagnostics":
 * the name of a call comes first). */
static Ex *unknown_call(Ast *a, LowerCtx *lc)
{
    const Cmd *later = cmd_tagged(a->text, TAG_LATER);
    lc->failed = 1;
    if (later) {
        diag_error(a->name_loc, "'%s' is not supported by this version of mgc", later->name);
        return NULL;
    }
    int ntab = 0;
    for (const Cmd *t = cmd_table; t->name; t++)
        ntab++;
    const char **cands = arena_alloc((size_t)(ntab + 1) * sizeof *cands);
    int nc = 0;
    static const CmdKind order[] = {CK_MATH, CK_STATEMENT, CK_SETTING, CK_FUNCTION};
    for (size_t k = 0; k < sizeof order / sizeof order[0]; k++)
        for (const Cmd *t = cmd_table; t->name; t++)
            if ((t->kind == order[k] || (order[k] == CK_FUNCTION && t->kind == CK_SCALAR)) && t->tag != TAG_LATER)
                cands[nc++] = t->name;
    diag_error(a->name_loc, "'%s' is not a function%s", a->text, diag_hint(a->text, (const char *const *)cands, nc));
    return NULL;
}

Ex *ev_lower_call(Eval *ev, Ast *a, LowerCtx *lc)
{
    return ev_lower_call_with(ev, a, NULL, lc);
}

/* first: the value of the first argument, already lowered (an element of an array that a
 * command applies to element by element, 0.8), or NULL */
Ex *ev_lower_call_with(Eval *ev, Ast *a, Ex *first, LowerCtx *lc)
{
    const char *f = a->text;
    int n = a->nargs;
    Ex *args[64];
    int nlow = n < 64 ? n : 64;
    const Cmd *c = cmd_find(f, CK_SCALAR), *m = cmd_find(f, CK_MATH);
    if (!c && !m)
        return unknown_call(a, lc);
    if (c && c->lo >= 0 && (n < c->lo || n > c->hi)) {
        arity_error(c->name, n < c->lo ? c->lo : c->hi, n, a->name_loc);
        lc->failed = 1;
        return NULL;
    }
    if (c && (c->flags & CMD_RAW_ARGS))
        return c->sfn(ev, a, first ? &first : NULL, n, c, lc);
    for (int i = 0; i < nlow; i++) {
        if (i == 0 && first) {
            args[0] = first;
            continue;
        }
        if (a->args[i]->kind == AST_EQ || a->args[i]->kind == AST_UNIT || a->args[i]->kind == AST_SPAN) {
            diag_error(a->args[i]->loc, "unexpected '%s' in the arguments of %s",
                       a->args[i]->kind == AST_EQ ? "=" : a->args[i]->kind == AST_SPAN ? "range" : "unit", f);
            lc->failed = 1;
            return NULL;
        }
        Val *v = ev_value(ev, a->args[i], lc);
        args[i] = NULL;
        if (v && v->kind != V_SCALAR) {
            diag_error(a->args[i]->loc, "%s expects a scalar, got %s", f, val_kind_name(v->kind));
            lc->failed = 1;
        } else if (v)
            args[i] = v->s;
    }
    if (lc->failed)
        return NULL;
    for (int i = 0; i < nlow; i++)
        if (!args[i])
            return NULL;
    if (m && m->sfn)
        return m->sfn(ev, a, args, n, m, lc);          /* sinDegrees, ...: written with another */
    if (m) {
        FnId fn = (FnId)m->variant;
        int want = fn_arity(fn);
        if (want == -1 && n < 2) {
            diag_error(a->name_loc, "%s expects 2 or more arguments, got %d", fn_name(fn), n);
            lc->failed = 1;
            return NULL;
        }
        if (want >= 0 && n != want) {
            arity_error(fn_name(fn), want, n, a->name_loc);
            lc->failed = 1;
            return NULL;
        }
        switch (fn) {
        case FN_SIN: case FN_COS: case FN_TAN: case FN_ASIN: case FN_ACOS: case FN_ATAN: case FN_SINH: case FN_COSH:
        case FN_TANH: case FN_EXP: case FN_LOG: case FN_LOG10:
            dims_kind(a->args[0]->loc, val_scalar(args[0]), udim_none(), arena_printf("the argument of %s", fn_name(fn)));
            break;
        case FN_ATAN2: case FN_MIN: case FN_MAX:
            for (int i = 1; i < n; i++)
                dims_same(a->args[i]->loc, fn_name(fn), val_scalar(args[0]), ast_source_text(a->args[0]->loc),
                          val_scalar(args[i]), ast_source_text(a->args[i]->loc));
            break;
        case FN_ABS: case FN_SIGN: case FN_FLOOR: case FN_CEIL: case FN_ROUND: case FN_INT: case FN_COUNT:
            break;
        }
        int sg;
        if (fn == FN_ABS && (sg = ev_const_sign(args[0])) != 0)
            return sg > 0 ? args[0] : ex_neg(args[0]);      /* Constant b+: abs(b) is b (1.3) */
        if ((fn == FN_LOG || fn == FN_LOG10) && args[0]->kind == EX_NUM && num_sign(args[0]->u.num) < 0) {
            diag_error(a->loc, "log of a negative number");
            lc->failed = 1;
            return NULL;
        }
        return ex_fn(fn, n, args);
    }
    return c->sfn(ev, a, args, n, c, lc);
}

/* sinDegrees, cosDegrees, tanDegrees: the argument in degrees (MATH_AS rows, variant: the FnId) */
Ex *cmd_degrees_in(Eval *ev, Ast *a, Ex **args, int n, const Cmd *c, LowerCtx *lc)
{
    (void)ev;
    if (n != c->lo) {
        arity_error(c->name, c->lo, n, a->name_loc);
        lc->failed = 1;
        return NULL;
    }
    Ex *k = ex_div(ex_sym(sym_pi()), ex_int(180));
    dims_kind(a->args[0]->loc, val_scalar(args[0]), udim_none(), arena_printf("the argument of %s", c->name));
    return ex_fn1((FnId)c->variant, ex_mul(args[0], k));
}

/* asinDegrees, acosDegrees, atanDegrees, atan2Degrees: the result in degrees */
Ex *cmd_degrees_out(Eval *ev, Ast *a, Ex **args, int n, const Cmd *c, LowerCtx *lc)
{
    (void)ev;
    if (n != c->lo) {
        arity_error(c->name, c->lo, n, a->name_loc);
        lc->failed = 1;
        return NULL;
    }
    Ex *k = ex_div(ex_sym(sym_pi()), ex_int(180));
    if (c->variant != FN_ATAN2)
        dims_kind(a->args[0]->loc, val_scalar(args[0]), udim_none(), arena_printf("the argument of %s", c->name));
    return ex_div(ex_fn((FnId)c->variant, n, args), k);
}

Ex *ev_name_value(Eval *ev, Ast *a, int marks, LowerCtx *lc)
{
    const char *name = a->text;
    if (ev_predefined(name) == PRE_T)
        return marks == 0 ? ex_sym(sym_t()) : marks == 1 ? ex_one : ex_zero;
    if (ev_predefined(name) == PRE_PI) {
        if (marks)
            return ex_zero;
        return ex_sym(sym_pi());
    }
    Ent *e = ev_lookup(ev, name);
    if (!e) {
        if (!lc->quiet_unknown)
            diag_error(a->loc, "'%s' is not declared", name);
        lc->failed = 1;
        return NULL;
    }
    if (e->kind == E_FAILED) {
        lc->failed = 1;
        return NULL;
    }
    e->used = 1;
    switch (e->kind) {
    case E_CONST:
        if (marks) {
            diag_error(a->loc, "'%s' is a constant; it has no time derivative", e->name);
            lc->failed = 1;
            return NULL;
        }
        return ex_sym(e->d[0]);
    case E_NAME: {
        Ex *v = ex_sym(e->d[0]);
        for (int k = 0; k < marks; k++)
            v = ev_apply_defs(ev, ex_dt(v));
        return v;
    }
    case E_VAR:
    case E_SPEC:
        if (marks > e->order && e->kind == E_VAR) {
            char q[MAX_ORDER + 1];
            int k = marks < MAX_ORDER ? marks : MAX_ORDER;
            memset(q, '\'', (size_t)k);
            q[k] = 0;
            if (marks > e->failed_order)    /* reported once; later uses are silent (Diagnostics) */
                diag_error(a->loc, "'%s%s' is not declared; declare Variable %s%s", e->name, q, e->name, q);
            if (marks > e->failed_order)
                e->failed_order = marks;
            lc->failed = 1;
            return NULL;
        }
        if (marks > MAX_ORDER) {
            diag_error(a->loc, "expression too large");
            lc->failed = 1;
            return NULL;
        }
        return ev_apply_defs(ev, ex_sym(ev_deriv_sym(e, marks)));
    case E_FRAME: case E_POINT: case E_ARRAY: case E_VEC: case E_DYAD:
        diag_error(a->loc, "'%s' is %s; a scalar is expected here", e->name,
                   e->kind == E_FRAME ? "a frame" : e->kind == E_POINT ? (e->particle ? "a particle" : "a point")
                   : e->kind == E_ARRAY ? (e->val && e->val->kind == V_MATRIX ? "a matrix" : "an array") : e->kind == E_VEC ? "a vector" : "a dyadic");
        lc->failed = 1;
        return NULL;
    case E_FAILED:
        break;
    }
    unreachable();
}

/* a scalar-valued expression */
Ex *ev_lower(Eval *ev, Ast *a, LowerCtx *lc)
{
    Val *v = ev_value(ev, a, lc);
    if (!v)
        return NULL;
    if (v->kind != V_SCALAR) {
        diag_error(a->loc, "a scalar is expected here, not %s", val_kind_name(v->kind));
        lc->failed = 1;
        return NULL;
    }
    return v->s;
}

int ev_literal(Ex *e) { return is_literal(e); }
