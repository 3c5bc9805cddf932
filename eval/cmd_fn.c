/* eval/cmd_fn.c - the functions of vectors and the symbolic commands
 * (language.md 7.5, 7.9, 11): System(...), Dot, Cross, Express, GetMagnitude,
 * Dt, D, Explicit, Evaluate, Expand, Factor, EvaluateToNumber. */
#include "cmd_fn.h"

#include "ctval.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- functions of vectors (FUNCTION rows) ---- */

static int elements(const Val *x)
{
    return x->kind == V_MATRIX ? x->rows * x->cols : x->rows;
}

/* an array or matrix of x's shape, elements to fill */
static Val *each_like(const Val *x)
{
    Val *out = arena_alloc(sizeof *out);
    *out = *x;
    out->el = arena_alloc((size_t)(elements(x) + 1) * sizeof *out->el);
    return out;
}

/* a scalar command applied to one scalar, as the element of an array or a vector's measure */
typedef struct EachCtx { Eval *ev; Ast *a; LowerCtx *lc; } EachCtx;
static Ex *each_cb(Ex *e, void *ctx)
{
    EachCtx *k = ctx;
    if (k->lc->failed)
        return e;
    Ex *r = ev_lower_call_with(k->ev, k->a, e, k->lc);
    return r ? r : e;
}

/* Expand, Factor, FactorQuadratic, Evaluate, EvaluateToNumber of an array or a matrix (each
 * element), or of a vector (each measure), language.md 0.8; of a scalar, the scalar command */
Val *cmd_each(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    (void)c;
    if (a->args[0]->kind == AST_NAME && !a->args[0]->suffix) {
        /* Expand(name) works on the name's definition (7.9): the scalar command sees the name */
        Ent *e = ev_lookup_in(ev, a->args[0]->text, 0);
        if (!e || e->kind != E_ARRAY) {
            Ex *x = ev_lower_call(ev, a, lc);
            return x ? val_scalar(x) : NULL;
        }
    }
    Val *x = cmd_arg(ev, a->args[0], lc);
    if (!x)
        return NULL;
    EachCtx k = {ev, a, lc};
    if (x->kind == V_SCALAR) {
        Ex *e = ev_lower_call_with(ev, a, x->s, lc);
        return e ? val_scalar(e) : NULL;
    }
    if (x->kind == V_VECTOR) {
        Vec *v = vec_map(x->v, each_cb, &k);
        return lc->failed ? NULL : val_vector(v);
    }
    if (x->kind == V_ARRAY || x->kind == V_MATRIX) {
        Val *out = each_like(x);
        for (int i = 0; i < elements(x) && !lc->failed; i++) {
            Val *el = x->el[i];
            if (el->kind == V_SCALAR) {
                Ex *e = ev_lower_call_with(ev, a, el->s, lc);
                out->el[i] = e ? val_scalar(e) : NULL;
            } else if (el->kind == V_VECTOR)
                out->el[i] = val_vector(vec_map(el->v, each_cb, &k));
            else
                out->el[i] = el;
        }
        return lc->failed ? NULL : out;
    }
    diag_error(a->args[0]->loc, "%s expects a scalar, a vector, an array or a matrix, got %s", a->text, val_kind_name(x->kind));
    lc->failed = 1;
    return NULL;
}

/* System(A, B, Q): a set of particles and bodies; a member that is not one is kept for
 * the getter, which refuses it with its reason.  A frame without mass (a RigidFrame) is a
 * member for the getters of frames (GetDynamics, GetStatics, the resultants: language.md 7.1),
 * and refused by the others: the set keeps it, and el[0], rows say which it is. */
Val *cmd_system(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    (void)c;
    ObjSet *s = arena_alloc(sizeof *s);
    s->v = arena_alloc((size_t)a->nargs * sizeof *s->v);
    Val *bad = NULL;
    for (int i = 0; i < a->nargs; i++) {
        Val *v = ev_object_value(ev, a->args[i], lc);
        if (!v)
            return NULL;
        if (v->kind == V_POINT && v->p->particle)
            s->v[s->n++] = (MObj){v->p, NULL};
        else if (v->kind == V_FRAME && v->f->body)
            s->v[s->n++] = (MObj){NULL, v->f};
        else if (v->kind == V_FRAME && !v->f->newtonian) {
            s->v[s->n++] = (MObj){NULL, v->f};
            if (!s->massless) {
                s->massless = i + 1;
                bad = v;
            }
        } else {
            Val *no = arena_alloc(sizeof *no);
            *no = *v;
            s->n = -1 - i;
            Val *out = arena_alloc(sizeof *out);
            out->kind = V_SET;
            out->set = s;
            out->el = arena_alloc(sizeof *out->el);
            out->el[0] = no;
            out->rows = i;
            return out;
        }
    }
    Val *out = arena_alloc(sizeof *out);
    out->kind = V_SET;
    out->set = s;
    if (bad) {
        out->el = arena_alloc(sizeof *out->el);
        out->el[0] = bad;
        out->rows = s->massless - 1;
    }
    return out;
}

/* Dot (variant 0) and Cross (1) */
Val *cmd_dot_cross(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    int dot = c->variant == 0;
    Val *x = cmd_arg(ev, a->args[0], lc), *y = cmd_arg(ev, a->args[1], lc);
    if (!x || !y)
        return NULL;
    if (dot && x->kind == V_DYADIC && y->kind == V_VECTOR) {
        Vec *v;
        return dyad_dot_vec(x->d, y->v, &v) ? val_vector(v) : cmd_fail(a->loc, lc);
    }
    if (dot && x->kind == V_VECTOR && y->kind == V_DYADIC) {
        Vec *v;
        return vec_dot_dyad(x->v, y->d, &v) ? val_vector(v) : cmd_fail(a->loc, lc);
    }
    if ((x->kind == V_ARRAY || x->kind == V_MATRIX) != (y->kind == V_ARRAY || y->kind == V_MATRIX)) {
        /* a vector with an array or matrix of vectors: element by element (0.9) */
        int left = x->kind == V_ARRAY || x->kind == V_MATRIX;
        Val *m = left ? x : y, *o = left ? y : x;
        if (o->kind == V_VECTOR) {
            Val *out = each_like(m);
            for (int i = 0; i < elements(m); i++) {
                Val *el = m->el[i];
                if (!el || el->kind != V_VECTOR) {
                    diag_error(a->args[left ? 0 : 1]->loc, "%s expects vectors, got %s with %s", c->name,
                               m->kind == V_ARRAY ? "an array" : "a matrix", el ? arena_printf("%s among its elements", val_kind_name(el->kind)) : "an unassigned element");
                    lc->failed = 1;
                    return NULL;
                }
                Vec *u = left ? el->v : o->v, *w = left ? o->v : el->v;
                if (dot) {
                    Ex *e;
                    if (!vec_dot(u, w, &e))
                        return cmd_fail(a->loc, lc);
                    out->el[i] = val_scalar(e);
                } else {
                    Vec *v;
                    if (!vec_cross(u, w, &v))
                        return cmd_fail(a->loc, lc);
                    out->el[i] = val_vector(v);
                }
            }
            return out;
        }
    }
    if (x->kind != V_VECTOR || y->kind != V_VECTOR) {
        Ast *bad = x->kind != V_VECTOR ? a->args[0] : a->args[1];
        diag_error(bad->loc, "%s expects vectors, got %s", c->name, val_kind_name((x->kind != V_VECTOR ? x : y)->kind));
        lc->failed = 1;
        return NULL;
    }
    if (dot) {
        Ex *e;
        return vec_dot(x->v, y->v, &e) ? val_scalar(e) : cmd_fail(a->loc, lc);
    }
    Vec *v;
    return vec_cross(x->v, y->v, &v) ? val_vector(v) : cmd_fail(a->loc, lc);
}

Val *cmd_express(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    (void)c;
    Val *x = cmd_arg(ev, a->args[0], lc);
    Frame *fr = cmd_arg_frame(ev, a->args[1], lc);
    if (!x || !fr)
        return NULL;
    if (x->kind == V_VECTOR) {
        Vec *v;
        return vec_express(x->v, fr, &v) ? val_vector(v) : cmd_fail(a->loc, lc);
    }
    if (x->kind == V_DYADIC) {
        Dyad *d;
        if (!dyad_express(x->d, fr, &d))
            return cmd_fail(a->loc, lc);
        Val *v = arena_alloc(sizeof *v);
        v->kind = V_DYADIC;
        v->d = d;
        return v;
    }
    if (x->kind == V_ARRAY || x->kind == V_MATRIX) {
        /* each element (0.8): vectors in A's basis, scalars as they are */
        Val *out = each_like(x);
        for (int i = 0; i < elements(x); i++) {
            Vec *v;
            if (x->el[i]->kind != V_VECTOR)
                out->el[i] = x->el[i];
            else if (!vec_express(x->el[i]->v, fr, &v))
                return cmd_fail(a->loc, lc);
            else
                out->el[i] = val_vector(v);
        }
        return out;
    }
    diag_error(a->args[0]->loc, "Express expects a vector or a dyadic, got %s", val_kind_name(x->kind));
    lc->failed = 1;
    return NULL;
}

/* GetMagnitude (variant 0), GetMagnitudeSquared (1), GetUnitVector (2) */
Val *cmd_magnitude(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    Vec *v = cmd_arg_vec(ev, a->args[0], a->text, lc);
    if (!v)
        return NULL;
    Ex *d;
    if (!vec_dot(v, v, &d))
        return cmd_fail(a->loc, lc);
    if (c->variant == 1)
        return val_scalar(d);
    Ex *m = ex_pow(d, ex_rat(1, 2));
    if (c->variant == 0)
        return val_scalar(m);
    return val_vector(vec_scale(v, ex_powi(m, -1)));
}

/* GetAngleBetweenVectors (variant 0), GetAngleBetweenUnitVectors (1) */
Val *cmd_angle_between(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    Vec *x = cmd_arg_vec(ev, a->args[0], a->text, lc), *y = cmd_arg_vec(ev, a->args[1], a->text, lc);
    Ex *d, *xx, *yy;
    if (!x || !y)
        return NULL;
    if (!vec_dot(x, y, &d))
        return cmd_fail(a->loc, lc);
    if (c->variant == 1)
        return val_scalar(ex_fn1(FN_ACOS, d));
    if (!vec_dot(x, x, &xx) || !vec_dot(y, y, &yy))
        return cmd_fail(a->loc, lc);
    return val_scalar(ex_fn1(FN_ACOS, ex_mul(d, ex_pow(ex_mul(xx, yy), ex_rat(-1, 2)))));
}

/* Dt(v>, N), Dt(scalar), Dt(array) */
Val *cmd_dt_vec(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    (void)c;
    Val *x = cmd_arg(ev, a->args[0], lc);
    if (!x)
        return NULL;
    if (x->kind == V_VECTOR) {
        if (a->nargs != 2) {
            diag_error(a->loc, "Dt of a vector needs a frame: Dt(v>, N)");
            lc->failed = 1;
            return NULL;
        }
        Frame *fr = cmd_arg_frame(ev, a->args[1], lc);
        Vec *v;
        if (!fr)
            return NULL;
        return vec_dt(x->v, fr, &v) ? val_vector(vec_apply(v)) : cmd_fail(a->loc, lc);
    }
    if (x->kind == V_SCALAR && a->nargs == 1)
        return val_scalar(ev_apply_defs(ev, ex_dt(x->s)));
    if ((x->kind == V_ARRAY || x->kind == V_MATRIX) && a->nargs <= 2) {
        /* each element (0.8); vector elements need the frame: Dt(Array, N) */
        Frame *fr = NULL;
        if (a->nargs == 2 && !(fr = cmd_arg_frame(ev, a->args[1], lc)))
            return NULL;
        Val *out = each_like(x);
        for (int i = 0; i < elements(x); i++) {
            Val *el = x->el[i];
            Vec *v;
            if (el->kind == V_SCALAR)
                out->el[i] = val_scalar(ev_apply_defs(ev, ex_dt(el->s)));
            else if (el->kind != V_VECTOR || !fr) {
                diag_error(a->loc, el->kind == V_VECTOR ? "Dt of a vector needs a frame: Dt(v>, N)" : "Dt expects scalars or vectors, got %s",
                           val_kind_name(el->kind));
                lc->failed = 1;
                return NULL;
            } else if (!vec_dt(el->v, fr, &v))
                return cmd_fail(a->loc, lc);
            else
                out->el[i] = val_vector(vec_apply(v));
        }
        return out;
    }
    diag_error(a->loc, a->nargs == 2 ? "Dt(expr, frame) needs a vector" : "Dt expects one scalar");
    lc->failed = 1;
    return NULL;
}

/* a name to differentiate in (D's second argument) */
static Sym *diff_var(Ex *s, Ast *at, LowerCtx *lc)
{
    if (s->kind != EX_SYM) {
        diag_error(at->loc, "D needs a variable, a derivative, a constant or t as its second argument");
        lc->failed = 1;
        return NULL;
    }
    return s->u.sym;
}

/* D([f1; f2], [x, y]) and D(Array, [x, y]): the Jacobian, [i,j] = D(fi, xj); D([f1; f2], x):
 * each element (language.md 7.5) */
static Val *jacobian(Eval *ev, Ast *a, Val *f, LowerCtx *lc)
{
    int n = elements(f);
    Val *xv = cmd_arg(ev, a->args[1], lc);
    if (!xv)
        return NULL;
    if (xv->kind != V_SCALAR && f->kind == V_MATRIX && f->rows != 1 && f->cols != 1) {
        diag_error(a->args[0]->loc, "D of a matrix needs a column or a row of functions, not a %dx%d matrix", f->rows, f->cols);
        lc->failed = 1;
        return NULL;
    }
    for (int i = 0; i < n; i++)
        if (f->el[i]->kind != V_SCALAR && (xv->kind != V_SCALAR || f->el[i]->kind != V_VECTOR)) {
            diag_error(a->args[0]->loc, "D of an array needs scalar elements; element %d is %s", i + 1, val_kind_name(f->el[i]->kind));
            lc->failed = 1;
            return NULL;
        }
    if (xv->kind == V_SCALAR) {
        Sym *s = diff_var(xv->s, a->args[1], lc);
        if (!s)
            return NULL;
        Val *out = each_like(f);
        for (int i = 0; i < n; i++)
            out->el[i] = f->el[i]->kind == V_VECTOR ? val_vector(vec_diff(f->el[i]->v, s)) : val_scalar(ex_diff(f->el[i]->s, s));
        return out;
    }
    if ((xv->kind != V_MATRIX || (xv->rows != 1 && xv->cols != 1)) && xv->kind != V_ARRAY) {
        diag_error(a->args[1]->loc, "D expects a name or a list of names [x, y] to differentiate in, got %s", val_kind_name(xv->kind));
        lc->failed = 1;
        return NULL;
    }
    int m = elements(xv);
    Sym **vars = arena_alloc((size_t)(m + 1) * sizeof *vars);
    for (int j = 0; j < m; j++) {
        if (xv->el[j]->kind != V_SCALAR) {
            diag_error(a->args[1]->loc, "D needs a variable, a derivative, a constant or t as its second argument");
            lc->failed = 1;
            return NULL;
        }
        if (!(vars[j] = diff_var(xv->el[j]->s, a->args[1], lc)))
            return NULL;
    }
    Val *out = arena_alloc(sizeof *out);
    out->kind = V_MATRIX;
    out->rows = n;
    out->cols = m;
    out->el = arena_alloc((size_t)(n * m + 1) * sizeof *out->el);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < m; j++)
            out->el[i * m + j] = val_scalar(ex_diff(f->el[i]->s, vars[j]));
    return out;
}

/* D(v>, q): the partial of a vector; D of a scalar is the scalar command */
Val *cmd_d_vec(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    (void)c;
    Val *x = cmd_arg(ev, a->args[0], lc);
    if (!x)
        return NULL;
    if (x->kind == V_ARRAY || x->kind == V_MATRIX)
        return jacobian(ev, a, x, lc);
    if (x->kind == V_SCALAR) {
        Ex *e = ev_lower_call_with(ev, a, x->s, lc);
        return e ? val_scalar(e) : NULL;
    }
    if (x->kind != V_VECTOR) {
        diag_error(a->args[0]->loc, "D expects a scalar, a vector, an array or a column, got %s", val_kind_name(x->kind));
        lc->failed = 1;
        return NULL;
    }
    Ex *s = ev_lower(ev, a->args[1], lc);
    if (!s)
        return NULL;
    if (s->kind != EX_SYM) {
        diag_error(a->args[1]->loc, "D needs a variable, a derivative, a constant or t as its second argument");
        lc->failed = 1;
        return NULL;
    }
    return val_vector(vec_diff(x->v, s->u.sym));
}

/* DtDt( expr ) and DtDt( v>, A ) (language.md 7.5): Dt( Dt( ... ) ), with the frame in both */
Val *cmd_dtdt(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    (void)c;
    Ast *inner = ast_new(AST_CALL, a->loc), *outer = ast_new(AST_CALL, a->loc);
    inner->text = outer->text = "Dt";
    inner->name_loc = outer->name_loc = a->name_loc;
    for (int i = 0; i < a->nargs; i++)
        ast_add_arg(inner, a->args[i]);
    ast_add_arg(outer, inner);
    for (int i = 1; i < a->nargs; i++)
        ast_add_arg(outer, a->args[i]);
    return ev_value(ev, outer, lc);
}

/* Explicit of a scalar, a vector or each element of an array */
Val *cmd_explicit_val(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    (void)c;
    Val *x = cmd_arg(ev, a->args[0], lc);
    if (!x)
        return NULL;
    if (x->kind == V_VECTOR)
        return val_vector(vec_map(x->v, cmd_explicit_cb, NULL));
    if (x->kind == V_SCALAR)
        return val_scalar(ex_explicit(x->s));
    if (x->kind == V_ARRAY) {
        Val *out = cmd_array_of(0, NULL);
        out->rows = x->rows;
        out->el = arena_alloc((size_t)(x->rows + 1) * sizeof *out->el);
        for (int i = 0; i < x->rows; i++)
            out->el[i] = x->el[i]->kind == V_SCALAR ? val_scalar(ex_explicit(x->el[i]->s)) : x->el[i];
        return out;
    }
    return x;
}

/* ---- symbolic commands of scalars (SCALAR rows, called by ev_lower_call) ---- */

/* Evaluate(expr, x = value, ...) */
Ex *cmd_evaluate(Eval *ev, Ast *a, Ex **args, int n, const Cmd *c, LowerCtx *lc)
{
    (void)c;
    Ex *e = args ? args[0] : ev_lower(ev, a->args[0], lc);
    for (int i = 1; i < n && e; i++) {
        Ast *eq = a->args[i];
        if (eq->kind != AST_EQ) {
            diag_error(eq->loc, "Evaluate expects 'name = value' after the expression");
            lc->failed = 1;
            return NULL;
        }
        Ex *x = ev_lower(ev, eq->a, lc), *v = ev_lower(ev, eq->b, lc);
        if (!x || !v)
            return NULL;
        if (x->kind != EX_SYM) {
            diag_error(eq->a->loc, "Evaluate can only substitute a name");
            lc->failed = 1;
            return NULL;
        }
        e = ev_subst_one(ex_explicit(e), x->u.sym, v);
    }
    return e;
}

/* sqrt(x), Squared(x) */
Ex *cmd_sqrt(Eval *ev, Ast *a, Ex **args, int n, const Cmd *c, LowerCtx *lc)
{
    (void)ev;
    (void)n;
    int sq = c->variant == 0;          /* sqrt; 1: Squared */
    if (sq && args[0]->kind == EX_NUM && num_sign(args[0]->u.num) < 0) {
        diag_error(a->loc, "sqrt of a negative number");
        lc->failed = 1;
        return NULL;
    }
    Ex *x = args[0];
    int sg;
    if (sq && x->kind == EX_MUL && x->u.mul.n == 1 && num_is_one(x->u.mul.coef) &&
        num_eq(x->u.mul.exps[0], num_int(2)) && (sg = ev_const_sign(x->u.mul.bases[0])) != 0)
        return sg > 0 ? x->u.mul.bases[0] : ex_neg(x->u.mul.bases[0]);  /* Constant b+: sqrt(b^2) is b (1.3) */
    return ex_pow(x, sq ? ex_rat(1, 2) : ex_int(2));
}

Ex *cmd_dt(Eval *ev, Ast *a, Ex **args, int n, const Cmd *c, LowerCtx *lc)
{
    (void)c;
    if (n != 1) {
        if (n == 2)
            diag_error(a->name_loc, "'Dt of a vector' is not supported by this version of mgc");
        else
            diag_error(a->name_loc, "Dt expects 1 argument, got %d", n);
        lc->failed = 1;
        return NULL;
    }
    return ev_apply_defs(ev, ex_dt(args[0]));
}

Ex *cmd_d(Eval *ev, Ast *a, Ex **args, int n, const Cmd *c, LowerCtx *lc)
{
    (void)ev;
    (void)n;
    (void)c;
    if (args[1]->kind != EX_SYM) {
        diag_error(a->args[1]->loc, "D needs a variable, a derivative, a constant or t as its second argument");
        lc->failed = 1;
        return NULL;
    }
    return ex_diff(args[0], args[1]->u.sym);
}

Ex *cmd_explicit(Eval *ev, Ast *a, Ex **args, int n, const Cmd *c, LowerCtx *lc)
{
    (void)ev;
    (void)a;
    (void)n;
    (void)c;
    (void)lc;
    return ex_explicit(args[0]);
}

/* Expand(name) and Factor(name) work on the name's definition */
static Ex *definition_of(Ast *a, Ex *x)
{
    if (a->kind == AST_NAME && x->kind == EX_SYM && x->u.sym->kind == SYM_NAME)
        return x->u.sym->def;
    return x;
}

Ex *cmd_expand(Eval *ev, Ast *a, Ex **args, int n, const Cmd *c, LowerCtx *lc)
{
    (void)ev;
    (void)n;
    (void)c;
    (void)lc;
    return ex_expand(definition_of(a->args[0], args[0]));
}

/* Factor, FactorQuadratic, FactorLinear: simplification commands, mathematically equal to
 * their argument, that never fail (language.md 7.9): common factors out, or the terms
 * collected in the listed names.  A listed name that is no longer a symbol (a dependent
 * speed that SolveDt defined, which its definition replaced) is not collected in. */
Ex *cmd_factor(Eval *ev, Ast *a, Ex **args, int n, const Cmd *c, LowerCtx *lc)
{
    (void)ev;
    (void)c;
    (void)lc;
    Ex *x = definition_of(a->args[0], args[0]);
    if (n == 1)
        return ex_factor(x);
    Sym **vars = arena_alloc((size_t)(n - 1) * sizeof *vars);
    int nv = 0;
    for (int i = 1; i < n; i++)
        if (args[i]->kind == EX_SYM && args[i]->u.sym->kind != SYM_PI)
            vars[nv++] = args[i]->u.sym;
    return nv ? ex_collect(x, nv, vars) : ex_factor(x);
}

/* GetCoefficient( eqs, x1, x2, ... ) (7.9): the matrix of D(eqs[i], xj) with the listed names
 * then set to 0, the coefficients of their first powers; one expression gives a row */
Val *cmd_coefficient(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    (void)c;
    Val *f = cmd_arg(ev, a->args[0], lc);
    if (!f)
        return NULL;
    int n = f->kind == V_SCALAR ? 1 : f->kind == V_ARRAY || f->kind == V_MATRIX ? elements(f) : -1;
    for (int i = 0; n > 0 && f->kind != V_SCALAR && i < n; i++)
        if (!f->el[i] || f->el[i]->kind != V_SCALAR)
            n = -1;
    if (n < 0) {
        diag_error(a->args[0]->loc, "GetCoefficient expects a scalar or an array of scalars, got %s", val_kind_name(f->kind));
        lc->failed = 1;
        return NULL;
    }
    int m = a->nargs - 1;
    Sym **x = arena_alloc((size_t)m * sizeof *x);
    Ex **zero = arena_alloc((size_t)m * sizeof *zero);
    for (int j = 0; j < m; j++) {
        Ex *s = ev_lower(ev, a->args[j + 1], lc);
        if (!s)
            return NULL;
        Ast *t = a->args[j + 1]->kind == AST_MARK ? a->args[j + 1]->a : a->args[j + 1];
        int sk = s->kind == EX_SYM ? (int)s->u.sym->kind : -1;
        if (sk != SYM_VAR && sk != SYM_SPEC && sk != SYM_CONST) {
            diag_error(a->args[j + 1]->loc, "GetCoefficient needs the names of variables, specified quantities or constants; "
                       "'%s' is %s", ast_source_text(a->args[j + 1]->loc),
                       sk == SYM_NAME ? "an assigned name" : t->kind != AST_NAME ? "not a name"
                       : sk < 0 ? "defined by an equation" : "not one");
            lc->failed = 1;
            return NULL;
        }
        x[j] = s->u.sym;
        zero[j] = ex_zero;
    }
    Val *out = arena_alloc(sizeof *out);
    out->kind = V_MATRIX;
    out->rows = n;
    out->cols = m;
    out->el = arena_alloc((size_t)(n * m + 1) * sizeof *out->el);
    for (int i = 0; i < n; i++) {
        Ex *e = ex_explicit(f->kind == V_SCALAR ? f->s : f->el[i]->s);
        for (int j = 0; j < m; j++)
            out->el[i * m + j] = val_scalar(ex_subst_n(ex_diff(e, x[j]), m, x, zero));
    }
    return out;
}

/* EvaluateToNumber( expr [, x = v [unit], ...] ), EvaluateAtInput (7.7) outside an Input item:
 * the values at compile time (ctval.c), with the listed ones in place of those names' */
Ex *cmd_to_number(Eval *ev, Ast *a, Ex **args, int n, const Cmd *c, LowerCtx *lc)
{
    (void)n;
    (void)c;
    Ex *e = args ? args[0] : ev_lower(ev, a->args[0], lc);
    if (!e || !(e = ct_listed(ev, a, 1, e, lc)))
        return NULL;
    double v;
    const char *missing;
    if (!ct_number(ev, e, &v, &missing)) {
        diag_error(a->args[0]->loc, "'%s' has no value; %s needs a number", missing, c->name);
        lc->failed = 1;
        return NULL;
    }
    return ex_float(v, NULL);
}

/* Input( x ): the value of x (an expression) at compile time, in SI units (7.7) */
Ex *cmd_input_value(Eval *ev, Ast *a, Ex **args, int n, const Cmd *c, LowerCtx *lc)
{
    (void)n;
    (void)c;
    double v;
    const char *missing;
    if (!ct_number(ev, args[0], &v, &missing)) {
        diag_error(a->args[0]->loc, "'%s' has no Input value yet; Input( %s ) needs one", missing, missing);
        lc->failed = 1;
        return NULL;
    }
    return ex_float(v, NULL);
}

/* ---- math functions written with others (MATH_AS rows, 8) ---- */

/* sinDegrees, cosDegrees, tanDegrees: the argument in degrees (MATH_AS rows, variant: the FnId) */
Ex *cmd_degrees_in(Eval *ev, Ast *a, Ex **args, int n, const Cmd *c, LowerCtx *lc)
{
    (void)ev;
    if (n != c->lo) {
        cmd_arity_error(c->name, c->lo, n, a->name_loc);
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
        cmd_arity_error(c->name, c->lo, n, a->name_loc);
        lc->failed = 1;
        return NULL;
    }
    Ex *k = ex_div(ex_sym(sym_pi()), ex_int(180));
    if (c->variant != FN_ATAN2)
        dims_kind(a->args[0]->loc, val_scalar(args[0]), udim_none(), arena_printf("the argument of %s", c->name));
    return ex_div(ex_fn((FnId)c->variant, n, args), k);
}
