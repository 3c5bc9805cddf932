/* eval/cmd_lin.c - linearization (language.md 7.9): Linearize, Linearize0, Linearize1 and
 * GetTaylorSeries of scalars, vectors, arrays and matrices.
 *
 * The terms of total degree k of F's Taylor series about the point x = a are the k-th
 * derivative at eps = 0, over k!, of G(eps) = F(a + eps*(x - a)): one substitution of every
 * listed name at once (x -> a + eps*(x - a), the x on the right not substituted again), then
 * derivatives in the one symbol eps with D (7.5, sym/diff.c), each set to eps = 0.  For
 * k = 1 this is F's gradient at the point times x - a, Linearize's sum of D(F, xi)|p*(xi - ai),
 * and it costs one derivative of F instead of one per name.  Definitions are applied first
 * (assigned names written out, dependent speeds and accelerations by their definitions), so
 * they count through what they depend on. */
#include "cmd_lin.h"

#include <stdio.h>
#include <string.h>

/* the point: the listed names and their values */
typedef struct LinPoint {
    int n;
    Sym **x;
    Ex **a;
    Ex **rep;                   /* a + eps*(x - a) */
} LinPoint;

static Sym *eps_sym(void)
{
    /* one symbol for every call of a compilation, so that a memo of D in it stays right; a new
     * compilation (a new t: the fuzzer runs many in one process) has freed the old one's arena */
    static Sym *eps, *eps_t;
    if (!eps || eps_t != sym_t()) {
        eps = sym_new("eps%", SYM_CONST, 0, NULL);
        eps_t = sym_t();
    }
    return eps;
}

static const char *usage_of(const Cmd *c)
{
    return c->variant == LIN_TAYLOR ? "an expression, the degrees and the names to expand in: GetTaylorSeries( F, n1:n2, x1 = a1, x2 = a2, ... )"
                                    : arena_printf("an expression and the names to expand in: %s( F, x1 = a1, x2 = a2, ... )", c->name);
}

/* a value with an optional unit: `q = 10 deg` is its SI value */
static Ex *point_value(Eval *ev, Ast *b, LowerCtx *lc)
{
    if (b->kind != AST_UNIT)
        return ev_lower(ev, b, lc);
    Ex *v = ev_lower(ev, b->a, lc);
    double x;
    UnitValue u;
    if (!v)
        return NULL;
    if (!ev_literal(v) || !ev_numeric(ev, v, &x, NULL)) {
        diag_error(b->unit->loc, "a unit may only follow a numeric value");
        lc->failed = 1;
        return NULL;
    }
    if (!ev_unit(ev, b->unit, &u)) {
        lc->failed = 1;
        return NULL;
    }
    return u.factor == 1 ? v : ex_float(x * u.factor, NULL);
}

/* one name to expand in: a variable or one of its derivatives, a constant, a specified
 * quantity or t; NULL after the error */
static Sym *point_name(Eval *ev, Ast *t, const Cmd *c, LowerCtx *lc)
{
    Ast *nm = t->kind == AST_MARK ? t->a : t;
    int marks = t->kind == AST_MARK ? t->marks : 0;
    if (nm->kind != AST_NAME || nm->suffix) {
        diag_error(t->loc, "%s expands in variables, their derivatives, constants and specified quantities; '%s' is none of them",
                   c->name, ast_source_text(t->loc));
        lc->failed = 1;
        return NULL;
    }
    Ent *e = ev_lookup(ev, nm->text);
    if (e && (e->kind == E_VAR || e->kind == E_SPEC) && marks <= MAX_ORDER && (marks <= e->order || e->kind == E_SPEC)) {
        for (int k = marks; k >= 0; k--)
            if (e->def[k]) {
                /* a dependent quantity (SolveDt, Solve, x' = ...): F has its definition instead */
                diag_error(t->loc, "'%s' has a definition (line %d); %s expands in the quantities that define it",
                           ast_source_text(t->loc), e->def_line[k], c->name);
                lc->failed = 1;
                return NULL;
            }
    }
    Ex *x = ev_lower(ev, t, lc);
    if (!x)
        return NULL;
    if (x->kind != EX_SYM || x->u.sym->kind == SYM_NAME || x->u.sym->kind == SYM_PI) {
        diag_error(t->loc, "%s expands in variables, their derivatives, constants and specified quantities; '%s' is none of them",
                   c->name, ast_source_text(t->loc));
        lc->failed = 1;
        return NULL;
    }
    return x->u.sym;
}

/* the arguments from `first` on: `x = a` or `x` (about 0) */
static int read_point(Eval *ev, Ast *call, int first, const Cmd *c, LinPoint *p, LowerCtx *lc)
{
    int n = call->nargs - first;
    p->n = 0;
    p->x = arena_alloc((size_t)n * sizeof *p->x);
    p->a = arena_alloc((size_t)n * sizeof *p->a);
    p->rep = arena_alloc((size_t)n * sizeof *p->rep);
    Sym *eps = eps_sym();
    for (int i = first; i < call->nargs; i++) {
        Ast *g = call->args[i];
        int eq = g->kind == AST_EQ && g->op == '=';
        if (g->kind == AST_EQ && !eq) {
            diag_error(g->name_loc, "%s expects 'name = value' or a name after the expression", c->name);
            lc->failed = 1;
            continue;
        }
        Sym *x = point_name(ev, eq ? g->a : g, c, lc);
        Ex *a = eq ? point_value(ev, g->b, lc) : ex_zero;
        if (!x || !a)
            continue;
        for (int j = 0; j < p->n; j++)
            if (p->x[j] == x) {
                diag_error((eq ? g->a : g)->loc, "'%s' is listed twice", ast_source_text((eq ? g->a : g)->loc));
                lc->failed = 1;
            }
        p->x[p->n] = x;
        p->a[p->n] = a;
        p->rep[p->n] = ex_add(a, ex_mul(ex_sym(eps), ex_sub(ex_sym(x), a)));
        p->n++;
    }
    return !lc->failed;
}

/* the terms of degrees n1..n2 of e's Taylor series about p */
static Ex *taylor(Eval *ev, Ex *e, const LinPoint *p, int n1, int n2)
{
    Sym *eps = eps_sym();
    Ex *zero = ex_zero;
    e = ex_explicit(ev_apply_defs(ev, ex_explicit(e)));
    Ex *g = ex_subst_n(e, p->n, p->x, p->rep);
    Ex *sum = ex_zero;
    double fact = 1;
    for (int k = 0; k <= n2; k++) {
        if (k > 0) {
            g = ex_diff(g, eps);
            fact *= k;
        }
        if (ex_is_zero(g))
            break;
        if (k >= n1)
            sum = ex_add(sum, ex_mul(ex_rat(1, (int64_t)fact), ex_subst_n(g, 1, &eps, &zero)));
    }
    return sum;
}

typedef struct LinCtx { Eval *ev; const LinPoint *p; int n1, n2; } LinCtx;
static Ex *taylor_cb(Ex *e, void *ctx)
{
    LinCtx *k = ctx;
    return taylor(k->ev, e, k->p, k->n1, k->n2);
}

/* the degrees n1:n2 of GetTaylorSeries */
static int read_degrees(Eval *ev, Ast *r, int *n1, int *n2, LowerCtx *lc)
{
    if (r->kind != AST_SPAN || !r->a || !r->b) {
        diag_error(r->loc, "GetTaylorSeries expects the degrees as a range n1:n2 after the expression");
        lc->failed = 1;
        return 0;
    }
    Ast *ends[2] = {r->a, r->b};
    int *out[2] = {n1, n2};
    for (int i = 0; i < 2; i++) {
        Ex *v = ev_lower(ev, ends[i], lc);
        int64_t k;
        if (!v)
            return 0;
        if (!ex_is_int(v, &k) || k < 0 || k > 1000) {
            diag_error(ends[i]->loc, "the degrees of GetTaylorSeries are integers from 0 to 1000, not '%s'", ast_source_text(ends[i]->loc));
            lc->failed = 1;
            return 0;
        }
        *out[i] = (int)k;
    }
    if (*n1 > *n2) {
        diag_error(r->loc, "GetTaylorSeries expects degrees n1:n2 with n1 <= n2, not %d:%d", *n1, *n2);
        lc->failed = 1;
        return 0;
    }
    return 1;
}

/* Linearize (LIN_01), Linearize0 (LIN_0), Linearize1 (LIN_1), GetTaylorSeries (LIN_TAYLOR) */
Val *cmd_linearize(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    int taylor_form = c->variant == LIN_TAYLOR, first = taylor_form ? 2 : 1;
    if (a->nargs <= first) {
        diag_error(a->name_loc, "%s expects %s", c->name, usage_of(c));
        lc->failed = 1;
        return NULL;
    }
    int n1 = c->variant == LIN_1 ? 1 : 0, n2 = c->variant == LIN_0 ? 0 : 1;
    if (taylor_form && !read_degrees(ev, a->args[1], &n1, &n2, lc))
        return NULL;
    Val *f = cmd_arg(ev, a->args[0], lc);
    LinPoint p;
    if (!read_point(ev, a, first, c, &p, lc) || !f)
        return NULL;
    LinCtx k = {ev, &p, n1, n2};
    Val *out = NULL;
    ex_divided_by_zero();
    switch (f->kind) {
    case V_SCALAR:
        out = val_scalar(taylor(ev, f->s, &p, n1, n2));
        break;
    case V_VECTOR:
        out = val_vector(vec_map(f->v, taylor_cb, &k));
        break;
    case V_ARRAY:
    case V_MATRIX: {
        int n = f->kind == V_MATRIX ? f->rows * f->cols : f->rows;
        out = arena_alloc(sizeof *out);
        *out = *f;
        out->ent = NULL;
        out->el = arena_alloc((size_t)(n + 1) * sizeof *out->el);
        for (int i = 0; i < n; i++) {
            Val *el = f->el[i];
            if (!el)
                out->el[i] = NULL;
            else if (el->kind == V_SCALAR)
                out->el[i] = val_scalar(taylor(ev, el->s, &p, n1, n2));
            else if (el->kind == V_VECTOR)
                out->el[i] = val_vector(vec_map(el->v, taylor_cb, &k));
            else {
                diag_error(a->args[0]->loc, "%s expects scalar or vector elements; element %d is %s", c->name, i + 1,
                           val_kind_name(el->kind));
                lc->failed = 1;
                return NULL;
            }
        }
        break;
    }
    case V_DYADIC: case V_FRAME: case V_POINT: case V_SET:
        diag_error(a->args[0]->loc, "%s expects a scalar, a vector, an array or a matrix, got %s", c->name, val_kind_name(f->kind));
        lc->failed = 1;
        return NULL;
    }
    if (ex_divided_by_zero() && !ex_budget_spent()) {
        diag_error(a->args[0]->loc, "'%s' divides by zero at the point of %s", ast_source_text(a->args[0]->loc), c->name);
        lc->failed = 1;
        return NULL;
    }
    return out;
}
