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

static const char *const ignored_cmds[] = {"Help", "Plot", "SetWorkingDirectory", "Run", NULL};

/* Commands and functions of language.md that this version does not build. */
static const char *const known_cmds[] = {
    "Linearize", "Zee", "FactorLinear", "GetTaylorSeries", "Factorial", "Spline", "randomInteger",
    "AddTorqueDamper", "AddForceInverseSquare", "AddForceLinearActuator", "SetDt",
    "GetForceSpringPotentialEnergy", "GetGeneralizedMomentum", "GetInertiaMatrix", NULL};

int ev_is_later_cmd(const char *name)
{
    for (int i = 0; known_cmds[i]; i++)
        if (name_eq(name, known_cmds[i]))
            return 1;
    return 0;
}

int ev_is_ignored_cmd(const char *name)
{
    for (int i = 0; ignored_cmds[i]; i++)
        if (name_eq(name, ignored_cmds[i]))
            return 1;
    return 0;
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

/* DtDt( expr ) and DtDt( v>, A ) (language.md 7.5): Dt( Dt( ... ) ), with the frame in both */
Ast *ev_dtdt(Ast *a)
{
    if (a->kind != AST_CALL || !name_eq(a->text, "DtDt") || a->nargs < 1)
        return a;
    Ast *inner = ast_new(AST_CALL, a->loc), *outer = ast_new(AST_CALL, a->loc);
    inner->text = outer->text = "Dt";
    inner->name_loc = outer->name_loc = a->name_loc;
    for (int i = 0; i < a->nargs; i++)
        ast_add_arg(inner, a->args[i]);
    ast_add_arg(outer, inner);
    for (int i = 1; i < a->nargs; i++)
        ast_add_arg(outer, a->args[i]);
    return outer;
}

Ex *ev_lower_call(Eval *ev, Ast *a, LowerCtx *lc)
{
    return ev_lower_call_with(ev, a, NULL, lc);
}

/* first: the value of the first argument, already lowered (an element of an array that a
 * command applies to element by element, 0.8), or NULL */
Ex *ev_lower_call_with(Eval *ev, Ast *a, Ex *first, LowerCtx *lc)
{
    a = ev_dtdt(a);
    const char *f = a->text;
    int n = a->nargs;
    Ex *args[64];
    int nlow = n < 64 ? n : 64;
    const Cmd *c = cmd_find(f, CMD_SCALAR);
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
        if (a->args[i]->kind == AST_EQ || a->args[i]->kind == AST_UNIT) {
            diag_error(a->args[i]->loc, "unexpected '%s' in the arguments of %s",
                       a->args[i]->kind == AST_EQ ? "=" : "unit", f);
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
    int fn = fn_lookup(f);
    if (fn >= 0) {
        int want = fn_arity((FnId)fn);
        if (want == -1 && n < 2) {
            diag_error(a->name_loc, "%s expects 2 or more arguments, got %d", fn_name((FnId)fn), n);
            lc->failed = 1;
            return NULL;
        }
        if (want >= 0 && n != want) {
            arity_error(fn_name((FnId)fn), want, n, a->name_loc);
            lc->failed = 1;
            return NULL;
        }
        switch ((FnId)fn) {
        case FN_SIN: case FN_COS: case FN_TAN: case FN_ASIN: case FN_ACOS: case FN_ATAN: case FN_SINH: case FN_COSH:
        case FN_TANH: case FN_EXP: case FN_LOG: case FN_LOG10:
            dims_kind(a->args[0]->loc, val_scalar(args[0]), udim_none(), arena_printf("the argument of %s", fn_name((FnId)fn)));
            break;
        case FN_ATAN2: case FN_MIN: case FN_MAX:
            for (int i = 1; i < n; i++)
                dims_same(a->args[i]->loc, fn_name((FnId)fn), val_scalar(args[0]), ast_source_text(a->args[0]->loc),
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
        return ex_fn((FnId)fn, n, args);
    }
    static const struct { const char *name; FnId fn; int deg; } degs[] = {
        {"sinDegrees", FN_SIN, 1}, {"cosDegrees", FN_COS, 1}, {"tanDegrees", FN_TAN, 1},
        {"asinDegrees", FN_ASIN, 2}, {"acosDegrees", FN_ACOS, 2}, {"atanDegrees", FN_ATAN, 2},
        {"atan2Degrees", FN_ATAN2, 2},
    };
    for (size_t i = 0; i < sizeof degs / sizeof degs[0]; i++) {
        if (!name_eq(f, degs[i].name))
            continue;
        int want = degs[i].fn == FN_ATAN2 ? 2 : 1;
        if (n != want) {
            arity_error(degs[i].name, want, n, a->name_loc);
            lc->failed = 1;
            return NULL;
        }
        Ex *k = ex_div(ex_sym(sym_pi()), ex_int(180));
        if (degs[i].deg == 1 || degs[i].fn != FN_ATAN2)
            dims_kind(a->args[0]->loc, val_scalar(args[0]), udim_none(), arena_printf("the argument of %s", degs[i].name));
        if (degs[i].deg == 1)
            return ex_fn1(degs[i].fn, ex_mul(args[0], k));
        return ex_div(ex_fn(degs[i].fn, n, args), k);
    }
    if (c)
        return c->sfn(ev, a, args, n, c, lc);
    for (int i = 0; known_cmds[i]; i++)
        if (name_eq(f, known_cmds[i])) {
            diag_error(a->name_loc, "'%s' is not supported by this version of mgc", known_cmds[i]);
            lc->failed = 1;
            return NULL;
        }
    /* language.md, "Diagnostics": an unknown function, with the did-you-mean hint among the
     * functions of section 8 and the commands written without a receiver */
    static const char *const other_fns[] = {
        "sinDegrees", "cosDegrees", "tanDegrees", "asinDegrees", "acosDegrees", "atanDegrees", "atan2Degrees",
        "Solve", "SolveDt", "Echo", "Constrain",
    };
    enum { NOTHER = sizeof other_fns / sizeof other_fns[0] };
    int ntab = 0;
    for (const Cmd *t = cmd_table; t->name; t++)
        ntab++;
    const char **cands = arena_alloc((size_t)(FN_COUNT + NOTHER + ntab) * sizeof *cands);
    int nc = 0;
    for (int i = 0; i < FN_COUNT; i++)
        cands[nc++] = fn_name((FnId)i);
    for (int i = 0; i < NOTHER; i++)
        cands[nc++] = other_fns[i];
    for (const Cmd *t = cmd_table; t->name; t++)
        if (t->kind != CMD_METHOD)
            cands[nc++] = t->name;
    diag_error(a->name_loc, "'%s' is not a function%s", f, diag_hint(f, (const char *const *)cands, nc));
    lc->failed = 1;
    return NULL;
}

Ex *ev_name_value(Eval *ev, Ast *a, int marks, LowerCtx *lc)
{
    const char *name = a->text;
    if (name_eq(name, "t"))
        return marks == 0 ? ex_sym(sym_t()) : marks == 1 ? ex_one : ex_zero;
    if (name_eq(name, "pi")) {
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
