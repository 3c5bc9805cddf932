/* eval/value.c - values of expressions beyond scalars: vectors, dyadics,
 * matrices, arrays, frames, points and sets of objects; kinematic names
 * (p_O_P>, v_P_N>, w_B_A>, B_A, Force_P>); vector functions. */
#include "value.h"

#include "dims.h"
#include "lower.h"
#include "matrix.h"
#include "symtab.h"
#include "transcript.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

Val *val_scalar(Ex *s)
{
    Val *v = arena_alloc(sizeof *v);
    v->kind = V_SCALAR;
    v->s = s;
    return v;
}

Val *val_vector(Vec *x)
{
    Val *v = arena_alloc(sizeof *v);
    v->kind = V_VECTOR;
    v->v = x;
    return v;
}

static Val *val_dyad(Dyad *d)
{
    Val *v = arena_alloc(sizeof *v);
    v->kind = V_DYADIC;
    v->d = d;
    return v;
}

static Val *val_matrix(int rows, int cols)
{
    Val *v = arena_alloc(sizeof *v);
    v->kind = V_MATRIX;
    v->rows = rows;
    v->cols = cols;
    v->el = arena_alloc((size_t)(rows * cols + 1) * sizeof *v->el);
    return v;
}

static Val *val_array(int n)
{
    Val *v = arena_alloc(sizeof *v);
    v->kind = V_ARRAY;
    v->rows = n;
    v->el = arena_alloc((size_t)(n + 1) * sizeof *v->el);
    return v;
}

const char *val_kind_name(VKind k)
{
    switch (k) {
    case V_SCALAR: return "a scalar";
    case V_VECTOR: return "a vector";
    case V_DYADIC: return "a dyadic";
    case V_MATRIX: return "a matrix";
    case V_ARRAY: return "an array";
    case V_FRAME: return "a frame";
    case V_POINT: return "a point";
    case V_SET: return "a set of objects";
    }
    return "a value";
}

void val_to_zline(ZpLine *l, Val *v)
{
    switch (v->kind) {
    case V_SCALAR: zp_value(l, v->s); return;
    case V_VECTOR: vec_to_zline(l, v->v); return;
    case V_DYADIC: dyad_to_zline(l, v->d); return;
    case V_MATRIX:
        zp_text(l, "[");
        for (int i = 0; i < v->rows; i++)
            for (int j = 0; j < v->cols; j++) {
                Val *e = v->el[i * v->cols + j];
                if (i || j)
                    zp_text(l, j ? ", " : ";  ");
                if (e)
                    val_to_zline(l, e);
                else
                    zp_text(l, "?");
            }
        zp_text(l, "]");
        return;
    case V_ARRAY:
        zp_text(l, "[");
        for (int i = 0; i < v->rows; i++) {
            if (i)
                zp_text(l, ";  ");
            if (v->el[i])
                val_to_zline(l, v->el[i]);
            else
                zp_text(l, "?");
        }
        zp_text(l, "]");
        return;
    case V_FRAME: zp_text(l, v->f->name); return;
    case V_POINT: zp_text(l, v->p->name); return;
    case V_SET: zp_text(l, "System"); return;
    }
    zp_text(l, "?");
}

char *val_text(Val *v)
{
    ZpLine *l = zp_line();
    val_to_zline(l, v);
    return zp_plain(l);
}

void ev_respond(Eval *ev, const char *name, Val *v)
{
    if (tr_responding(ev)) {    /* the text of a response nobody reads is not built */
        ZpLine *l = zp_line();
        val_to_zline(l, v);
        tr_respond(ev, name, l);
    }
}

/* language.md 0.7, 11.2: Echo(KE) and a lone KE print the definitions of the assigned names
 * the expression mentions, one level deep (the names inside a definition stay names) */
static Ex *open_name(Sym *s, void *ctx)
{
    (void)ctx;
    return s->kind == SYM_NAME && s->def ? s->def : NULL;
}

static Ex *open_names(Ex *e, void *ctx)
{
    return ex_subst(e, open_name, ctx);
}

static Val *val_open_names(Val *v)
{
    switch (v->kind) {
    case V_SCALAR: return val_scalar(open_names(v->s, NULL));
    case V_VECTOR: return val_vector(vec_map(v->v, open_names, NULL));
    case V_MATRIX: case V_ARRAY: {
        Val *r = arena_alloc(sizeof *r);
        *r = *v;
        int n = v->kind == V_MATRIX ? v->rows * v->cols : v->rows;
        r->el = arena_alloc((size_t)(n + 1) * sizeof *r->el);
        for (int i = 0; i < n; i++)
            r->el[i] = v->el[i] ? val_open_names(v->el[i]) : NULL;
        return r;
    }
    case V_DYADIC: case V_FRAME: case V_POINT: case V_SET:
        return v;
    }
    return v;
}

void ev_respond_expr(Eval *ev, const char *text, Val *v)
{
    if (tr_responding(ev))
        ev_respond(ev, text, val_open_names(v));
}

/* the current definitions applied to a stored value */
static Val *val_apply(Eval *ev, Val *v)
{
    if (v->kind == V_SCALAR)
        return val_scalar(ev_apply_defs(ev, v->s));
    if (v->kind == V_VECTOR)
        return val_vector(vec_apply(v->v));
    return v;
}

/* ---- objects by name ---- */

static Ent *object(Eval *ev, const char *name)
{
    return ev_lookup_in(ev, name, 1);
}

static Frame *frame_named(Eval *ev, const char *name)
{
    Ent *e = object(ev, name);
    return e && e->kind == E_FRAME ? e->frame : NULL;
}

static int need_newtonian(Ast *a, LowerCtx *lc)
{
    if (!mech || !mech->N) {
        diag_error(a->loc, "no NewtonianFrame has been declared");
        lc->failed = 1;
        return 0;
    }
    return 1;
}

static Val *mech_error(Loc loc, LowerCtx *lc)
{
    if (!mech->err_silent) {    /* else it follows from a reported error (a failed SetMass) */
        diag_error(loc, "%s", mech->err);
        mech_err_reported();
    }
    lc->failed = 1;
    return NULL;
}

/* split "X_Y" into two declared objects; returns the number of ways */
static int split2(Eval *ev, const char *s, Ent **x, Ent **y)
{
    int ways = 0;
    for (const char *u = strchr(s, '_'); u; u = strchr(u + 1, '_')) {
        char *a = arena_strndup(s, (size_t)(u - s));
        Ent *ea = object(ev, a), *eb = object(ev, u + 1);
        if (ea && eb) {
            *x = ea;
            *y = eb;
            ways++;
        }
    }
    return ways;
}

/* p_, v_, a_, w_, alf_, Force_, Torque_ names; kind: 1 vector.  Returns 1 when the
 * name is a kinematic name (then *out is its value, or NULL after an error). */
static int kinematic_name(Eval *ev, Ast *a, Val **out, LowerCtx *lc)
{
    const char *s = a->text;
    const char *u = strchr(s, '_');
    if (!u || !mech)
        return 0;
    char *prefix = arena_strndup(s, (size_t)(u - s));
    const char *rest = u + 1;
    Ent *x = NULL, *y = NULL;
    Vec *v = NULL;
    int ok = 1;
    if (name_eq(prefix, "Force") || name_eq(prefix, "Torque")) {
        int torque = name_eq(prefix, "Torque");
        Ent *one = object(ev, rest);
        if (one) {
            if (torque ? one->kind != E_FRAME : one->kind != E_POINT)
                return 0;
            v = torque ? frame_torque(one->frame, NULL) : point_force(one->point, NULL);
        } else if (split2(ev, rest, &x, &y) == 1) {
            if (torque ? (x->kind != E_FRAME || y->kind != E_FRAME) : (x->kind != E_POINT || y->kind != E_POINT))
                return 0;
            v = torque ? frame_torque(x->frame, y->frame) : point_force(x->point, y->point);
        } else
            return 0;
        *out = val_vector(v);
        return 1;
    }
    int ways = split2(ev, rest, &x, &y);
    if (ways == 0)
        return 0;
    if (ways > 1) {
        diag_error(a->loc, "'%s>' is ambiguous: the underscores in its object names can be split in more than one way", s);
        lc->failed = 1;
        *out = NULL;
        return 1;
    }
    if (name_eq(prefix, "p") && x->kind == E_POINT && y->kind == E_POINT)
        ok = point_position(y->point, x->point, &v);
    else if (name_eq(prefix, "v") && x->kind == E_POINT && y->kind == E_FRAME)
        ok = point_velocity(x->point, y->frame, &v);
    else if (name_eq(prefix, "a") && x->kind == E_POINT && y->kind == E_FRAME)
        ok = point_acceleration(x->point, y->frame, &v);
    else if (name_eq(prefix, "w") && x->kind == E_FRAME && y->kind == E_FRAME)
        ok = frame_w(x->frame, y->frame, &v);
    else if (name_eq(prefix, "alf") && x->kind == E_FRAME && y->kind == E_FRAME)
        ok = frame_alf(x->frame, y->frame, &v);
    else
        return 0;
    if (!ok) {
        *out = mech_error(a->loc, lc);
        return 1;
    }
    *out = val_vector(v);
    return 1;
}

static Val *rotation_matrix(Frame *b, Frame *a, Loc loc, LowerCtx *lc)
{
    Ex *R[3][3];
    if (!frame_rotation(b, a, R))
        return mech_error(loc, lc);
    Val *m = val_matrix(3, 3);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            m->el[i * 3 + j] = val_scalar(R[i][j]);
    return m;
}

static Val *vector_name(Eval *ev, Ast *a, LowerCtx *lc)
{
    const char *s = a->text;
    Ent *e = ev_lookup(ev, arena_printf("%s>", s));
    if (e && e->kind == E_VEC)
        return val_apply(ev, e->val);
    if (e && e->kind == E_FAILED) {
        lc->failed = 1;
        return NULL;
    }
    size_t n = strlen(s);
    if (n >= 2) {
        char ax = s[n - 1];
        int i = ax == 'x' || ax == 'X' ? 0 : ax == 'y' || ax == 'Y' ? 1 : ax == 'z' || ax == 'Z' ? 2 : -1;
        if (i >= 0) {
            Frame *f = frame_named(ev, arena_strndup(s, n - 1));
            if (f)
                return val_vector(vec_unit(f, i));
        }
    }
    Val *v;
    if (kinematic_name(ev, a, &v, lc))
        return v;
    diag_error(a->loc, "'%s>' is not declared", s);
    lc->failed = 1;
    return NULL;
}

static Val *named_value(Eval *ev, Ast *a, Ent *e, LowerCtx *lc);

/* System, the set of every body and particle (0.10) */
static Val *system_value(Ast *a, LowerCtx *lc)
{
    if (!need_newtonian(a, lc))
        return NULL;
    Val *v = arena_alloc(sizeof *v);
    v->kind = V_SET;
    v->set = system_all();
    return v;
}

static Val *scalar_or_object(Eval *ev, Ast *a, LowerCtx *lc)
{
    const char *s = a->text;
    /* a quantity may be called `system` (0.3): in an expression the name is that quantity */
    if (ev_predefined(s) == PRE_SYSTEM && !ev_lookup_in(ev, s, 0))
        return system_value(a, lc);
    if (ev_predefined(s) == PRE_NEWTONIAN && mech && mech->N) {
        Val *v = arena_alloc(sizeof *v);
        v->kind = V_FRAME;
        v->f = mech->N;
        return v;
    }
    /* a name here is a quantity (0.2); t and pi are quantities, an object T does not hide them */
    Ent *e = ev_predefined(s) == PRE_T || ev_predefined(s) == PRE_PI ? NULL : ev_lookup(ev, s);
    if (e && ev_is_object_kind(e->kind)) {
        diag_error(a->loc, "'%s' is %s; a scalar is expected here", e->name,
                   e->kind == E_FRAME ? (e->body ? "a rigid body" : "a frame") : e->particle ? "a particle" : "a point");
        lc->failed = 1;
        return NULL;
    }
    return named_value(ev, a, e, lc);
}

/* an expression where an object is meant (language.md 0.2): a bare name is first looked up
 * among the objects */
Val *ev_object_value(Eval *ev, Ast *a, LowerCtx *lc)
{
    if (a->kind == AST_NAME && !a->suffix && ev_predefined(a->text) == PRE_SYSTEM)
        return system_value(a, lc);         /* System.GetKineticEnergy(), even with a quantity `system` */
    if (a->kind == AST_NAME && !a->suffix && ev_predefined(a->text) != PRE_NEWTONIAN) {
        Ent *e = object(ev, a->text);
        if (e)
            return named_value(ev, a, e, lc);
        e = ev_lookup_in(ev, a->text, 0);
        Val *v = ev_value(ev, a, lc);
        if (v && e && v->kind == V_SCALAR) {     /* its entity names it in a wrong-kind message */
            Val *named = arena_alloc(sizeof *named);
            *named = *v;
            named->ent = e;
            return named;
        }
        return v;
    }
    return ev_value(ev, a, lc);
}

/* the value of the entity e that the name a found (NULL: none) */
static Val *named_value(Eval *ev, Ast *a, Ent *e, LowerCtx *lc)
{
    const char *s = a->text;
    if (e && e->kind == E_FRAME) {
        Val *v = arena_alloc(sizeof *v);
        v->kind = V_FRAME;
        v->f = e->frame;
        v->ent = e;
        return v;
    }
    if (e && e->kind == E_POINT) {
        Val *v = arena_alloc(sizeof *v);
        v->kind = V_POINT;
        v->p = e->point;
        v->ent = e;
        return v;
    }
    if (e && e->kind == E_ARRAY)
        ev_ct_read(ev, e);
    if (e && e->kind == E_ARRAY && e->val->kind == V_MATRIX) {
        Val *v = val_matrix(e->val->rows, e->val->cols);
        for (int i = 0; i < e->val->rows * e->val->cols; i++)
            v->el[i] = val_apply(ev, e->val->el[i]);
        return v;
    }
    if (e && e->kind == E_ARRAY) {
        for (int i = 0; i < e->val->rows; i++)
            if (!e->val->el[i]) {
                if (!(i < e->nfailed_el && e->failed_el[i]))       /* reported where it failed */
                    diag_error(a->loc, "'%s[%d]' was never assigned", e->name, i + 1);
                lc->failed = 1;
                return NULL;
            }
        Val *v = val_array(e->val->rows);
        for (int i = 0; i < e->val->rows; i++)
            v->el[i] = val_apply(ev, e->val->el[i]);
        return v;
    }
    if (!e && mech && strchr(s, '_')) {
        Ent *x, *y;
        if (split2(ev, s, &x, &y) == 1 && x->kind == E_FRAME && y->kind == E_FRAME)
            return rotation_matrix(x->frame, y->frame, a->loc, lc);
    }
    Ex *x = ev_name_value(ev, a, 0, lc);
    return x ? val_scalar(x) : NULL;
}

/* ---- arithmetic ---- */

/* M^n, n a positive integer, of a square M: M*M*...*M (0.9) */
static Val *matrix_power(Val *x, Val *y, Ast *a, LowerCtx *lc)
{
    int r, c;
    int64_t n;
    mat_shape(x, &r, &c);
    if (y->kind != V_SCALAR || !ex_is_int(y->s, &n) || n < 1) {
        diag_error(a->b->loc, "the power of a matrix takes a positive integer exponent; use GetInverse for its inverse");
        lc->failed = 1;
        return NULL;
    }
    if (r != c) {
        diag_error(a->loc, "the power of a matrix needs a square matrix, not a %dx%d matrix", r, c);
        lc->failed = 1;
        return NULL;
    }
    if (n > 10000) {
        diag_error(a->loc, "expression too large");
        lc->failed = 1;
        return NULL;
    }
    if (r == 1) {
        Val *e = mat_at(x, 0, 0);
        if (e && e->kind == V_SCALAR)
            return val_scalar(ex_pow(e->s, y->s));
    }
    /* by squaring: the bits of n from the top */
    int top = 62;
    while (!((n >> top) & 1))
        top--;
    Val *p = x;
    for (int bit = top - 1; bit >= 0 && p; bit--) {
        p = mat_mul(p, p, a->loc, lc);
        if (p && ((n >> bit) & 1))
            p = mat_mul(p, x, a->loc, lc);
    }
    return p;
}

static Val *binary(Eval *ev, Ast *a, Val *x, Val *y, LowerCtx *lc)
{
    (void)ev;
    int op = a->op;
    VKind k = x->kind, l = y->kind;
    if (k == V_SCALAR && l == V_SCALAR) {
        Ex *r;
        switch (op) {
        case '+': r = ex_add(x->s, y->s); break;
        case '-': r = ex_sub(x->s, y->s); break;
        case '*': r = ex_mul(x->s, y->s); break;
        case '/':
            if (ex_is_zero(y->s)) {
                diag_error(a->b->loc, "division by zero in a constant expression");
                lc->failed = 1;
                return NULL;
            }
            r = ex_div(x->s, y->s);
            break;
        case '^':
            dims_pow(a->loc, x, y, ast_source_text(a->loc));
            r = ex_pow(x->s, y->s);
            if (ex_divided_by_zero() && !ex_budget_spent()) {
                diag_error(a->loc, "division by zero in a constant expression");
                lc->failed = 1;
                return NULL;
            }
            break;
        default: unreachable();
        }
        if (ex_overflowed()) {
            ex_clear_overflow();
            diag_error(a->loc, "number too large for exact arithmetic");
            lc->failed = 1;
            return NULL;
        }
        return val_scalar(r);
    }
    if (op == '+' || op == '-') {
        if (k == V_VECTOR && l == V_VECTOR)
            return val_vector(op == '+' ? vec_add(x->v, y->v) : vec_sub(x->v, y->v));
        if (k == V_DYADIC && l == V_DYADIC)
            return val_dyad(dyad_add(x->d, op == '+' ? y->d : dyad_scale(y->d, ex_int(-1))));
        if (mat_is(x) && mat_is(y))
            return mat_addsub(op, x, y, a->loc, lc);      /* an array is a column (0.9) */
        diag_error(a->loc, "cannot %s %s and %s", op == '+' ? "add" : "subtract", val_kind_name(k), val_kind_name(l));
        lc->failed = 1;
        return NULL;
    }
    if (op == '*') {
        if (k == V_SCALAR && l == V_VECTOR)
            return val_vector(vec_scale(y->v, x->s));
        if (k == V_VECTOR && l == V_SCALAR)
            return val_vector(vec_scale(x->v, y->s));
        if (k == V_SCALAR && l == V_DYADIC)
            return val_dyad(dyad_scale(y->d, x->s));
        if (k == V_DYADIC && l == V_SCALAR)
            return val_dyad(dyad_scale(x->d, y->s));
        if (k == V_VECTOR && l == V_VECTOR)
            return val_dyad(dyad_outer(x->v, y->v));
        if ((k == V_SCALAR && (l == V_ARRAY || l == V_MATRIX)) || ((k == V_ARRAY || k == V_MATRIX) && l == V_SCALAR)) {
            Val *arr = k == V_SCALAR ? y : x, *sc = k == V_SCALAR ? x : y;
            Val *r = arr->kind == V_ARRAY ? val_array(arr->rows) : val_matrix(arr->rows, arr->cols);
            int n = arr->kind == V_ARRAY ? arr->rows : arr->rows * arr->cols;
            for (int i = 0; i < n; i++) {
                r->el[i] = binary(ev, a, arr->el[i], sc, lc);
                if (!r->el[i])
                    return NULL;
            }
            return r;
        }
    }
    if (op == '*' && mat_is(x) && mat_is(y))
        return mat_mul(x, y, a->loc, lc);                  /* the matrix product (0.9) */
    if (op == '/' && l == V_SCALAR) {
        if (ex_is_zero(y->s)) {
            diag_error(a->b->loc, "division by zero in a constant expression");
            lc->failed = 1;
            return NULL;
        }
        if (k == V_VECTOR)
            return val_vector(vec_scale(x->v, ex_powi(y->s, -1)));
        if (k == V_DYADIC)
            return val_dyad(dyad_scale(x->d, ex_powi(y->s, -1)));
        if (mat_is(x)) {                                    /* M/k, element by element (0.9) */
            Val *r = arena_alloc(sizeof *r);
            *r = *x;
            int n = k == V_ARRAY ? x->rows : x->rows * x->cols;
            r->el = arena_alloc((size_t)(n + 1) * sizeof *r->el);
            for (int i = 0; i < n; i++)
                if (!(r->el[i] = binary(ev, a, x->el[i], y, lc)))
                    return NULL;
            return r;
        }
    }
    if (op == '/' && mat_is(y)) {
        diag_error(a->loc, "cannot divide by %s; multiply by its GetInverse", k == V_ARRAY ? "an array" : "a matrix");
        lc->failed = 1;
        return NULL;
    }
    if (op == '^' && mat_is(x))
        return matrix_power(x, y, a, lc);
    if (op == '^') {
        diag_error(a->loc, "'^' takes scalars only; use Dot(v>, v>) for the square of a vector");
        lc->failed = 1;
        return NULL;
    }
    diag_error(a->loc, "cannot %s %s by %s", op == '/' ? "divide" : "multiply", val_kind_name(k), val_kind_name(l));
    lc->failed = 1;
    return NULL;
}

/* ---- indexing and matrices ---- */

static int index_value(Eval *ev, Ast *a, int *out, LowerCtx *lc)
{
    Ex *e = ev_lower(ev, a, lc);
    int64_t v;
    if (!e)
        return 0;
    if (!ex_is_int(e, &v) || v < 1) {
        diag_error(a->loc, "an index must be a positive integer");
        lc->failed = 1;
        return 0;
    }
    *out = (int)v;
    return 1;
}

int ev_index_range(Eval *ev, Ast *a, int n, int *lo, int *hi, LowerCtx *lc)
{
    if (a->kind != AST_SPAN) {
        if (!index_value(ev, a, lo, lc))
            return 0;
        *hi = *lo;
        return 1;
    }
    if (!a->a) {                /* ':' alone: the whole range */
        *lo = 1;
        *hi = n;
        return 2;
    }
    if (!index_value(ev, a->a, lo, lc) || !index_value(ev, a->b, hi, lc))
        return 0;
    if (*hi < *lo) {
        diag_error(a->loc, "the range %d:%d is empty", *lo, *hi);
        lc->failed = 1;
        return 0;
    }
    return 2;
}

static int *span_list(int lo, int hi)
{
    int *v = arena_alloc((size_t)(hi - lo + 2) * sizeof *v);
    for (int i = lo; i <= hi; i++)
        v[i - lo] = i - 1;
    return v;
}

Val *ev_select(Eval *ev, Val *m, Ast *at, Ast **idx, int nidx, LowerCtx *lc)
{
    if (!mat_is(m) || nidx < 1 || nidx > 2) {
        if (mat_is(m))
            diag_error(at->loc, "%s takes one or two indices", m->kind == V_ARRAY ? "an array" : "a matrix");
        else
            diag_error(at->loc, "%s cannot be indexed", val_kind_name(m->kind));
        lc->failed = 1;
        return NULL;
    }
    int rows, cols;
    mat_shape(m, &rows, &cols);
    int ilo, ihi, jlo = 1, jhi = 1, ki, kj = 1;
    if (nidx == 1 && m->kind == V_MATRIX && rows == 1 && cols > 1) {
        /* a row takes one index, its column */
        ilo = ihi = 1;
        if (!(kj = ev_index_range(ev, idx[0], cols, &jlo, &jhi, lc)))
            return NULL;
        ki = 1;
    } else {
        if (nidx == 1 && m->kind == V_MATRIX && cols > 1 && idx[0]->kind == AST_SPAN) {
            diag_error(idx[0]->loc, "a range as the only index needs a row, a column or an array; this is %s", mat_desc(m));
            lc->failed = 1;
            return NULL;
        }
        if (!(ki = ev_index_range(ev, idx[0], rows, &ilo, &ihi, lc)))
            return NULL;
        if (nidx == 2 && !(kj = ev_index_range(ev, idx[1], cols, &jlo, &jhi, lc)))
            return NULL;
    }
    if (ihi > rows || jhi > cols) {
        int spans = ki == 2 || kj == 2;
        if (m->kind == V_ARRAY && nidx == 1 && !spans)
            diag_error(at->loc, "index %d is past the end of an array of length %d", ilo, rows);
        else if (!spans)
            diag_error(at->loc, "index [%d,%d] is past the end of a %dx%d matrix", ilo, jlo, rows, cols);
        else if (m->kind == V_ARRAY && nidx == 1)
            diag_error(at->loc, "index %d:%d is past the end of an array of length %d", ilo, ihi, rows);
        else
            diag_error(at->loc, "index [%s] is past the end of a %dx%d matrix",
                       ki == 2 ? arena_printf("%d:%d,%d%s", ilo, ihi, jlo, kj == 2 ? arena_printf(":%d", jhi) : "")
                               : arena_printf("%d,%d:%d", ilo, jlo, jhi), rows, cols);
        lc->failed = 1;
        return NULL;
    }
    if (ki == 1 && kj == 1)
        return mat_at(m, ilo - 1, jlo - 1);
    if (m->kind == V_ARRAY && nidx == 1) {      /* a[2:4] is an array */
        Val *r = val_array(ihi - ilo + 1);
        for (int i = ilo; i <= ihi; i++)
            r->el[i - ilo] = m->el[i - 1];
        return r;
    }
    return mat_select(m, ihi - ilo + 1, span_list(ilo, ihi), jhi - jlo + 1, span_list(jlo, jhi));
}

static Val *index_expr(Eval *ev, Ast *a, LowerCtx *lc)
{
    Ast *b = a->a;
    int spans = 0;
    for (int i = 0; i < a->nargs; i++)
        spans |= a->args[i]->kind == AST_SPAN;
    if (b->kind == AST_NAME && !b->suffix) {
        Ent *e = ev_lookup(ev, b->text);
        if (e && e->kind == E_FAILED) {
            lc->failed = 1;
            return NULL;
        }
        if (e && e->kind == E_ARRAY && e->val->kind != V_MATRIX && !spans) {
            int i;
            if (a->nargs != 1 || !index_value(ev, a->args[0], &i, lc)) {
                if (a->nargs != 1) {
                    diag_error(a->loc, "an array takes one index");
                    lc->failed = 1;
                }
                return NULL;
            }
            if (i > e->val->rows || !e->val->el[i - 1]) {
                if (!(i <= e->nfailed_el && e->failed_el[i - 1]))     /* reported where it failed */
                    diag_error(a->loc, "'%s[%d]' was never assigned", e->name, i);
                lc->failed = 1;
                return NULL;
            }
            ev_ct_read(ev, e);
            return val_apply(ev, e->val->el[i - 1]);
        }
    }
    Val *m = ev_value(ev, b, lc);
    if (!m)
        return NULL;
    if (m->kind == V_MATRIX && a->nargs == 1 && !spans && m->rows > 1 && m->cols > 1) {
        /* M[i] of a matrix that is neither a row nor a column: M[i,1] */
        Ast *two[2] = {a->args[0], NULL};
        Ast one = {0};
        one.kind = AST_NUM;
        one.text = "1";
        one.num = 1;
        one.loc = a->args[0]->loc;
        two[1] = &one;
        return ev_select(ev, m, a, two, 2, lc);
    }
    return ev_select(ev, m, a, a->args, a->nargs, lc);
}

/* [a, b; c, d] (language.md 0.9): elements that are scalars or vectors make a matrix of them;
 * a column of arrays and columns is stacked into an array ([Dyn; Extra]); elements that are
 * matrices (arrays as columns) are joined as blocks, the blocks of a row of equal heights and
 * the rows of equal widths */
static Val *matrix_literal(Eval *ev, Ast *a, LowerCtx *lc)
{
    int rows = a->nargs;
    int cols = a->args[0]->nargs;
    Val **v = arena_alloc((size_t)(rows * cols + 1) * sizeof *v);
    int blocks = 0, arrays = 0;
    for (int i = 0; i < rows; i++) {
        Ast *row = a->args[i];
        if (row->nargs != cols) {
            diag_error(row->loc, "row %d of the matrix has %d elements, row 1 has %d", i + 1, row->nargs, cols);
            lc->failed = 1;
            return NULL;
        }
        for (int j = 0; j < cols; j++) {
            Val *x = ev_value(ev, row->args[j], lc);
            if (!x)
                return NULL;
            v[i * cols + j] = x;
            blocks |= mat_is(x);
            arrays |= x->kind == V_ARRAY;
        }
    }
    if (!blocks) {
        Val *m = val_matrix(rows, cols);
        for (int i = 0; i < rows * cols; i++)
            m->el[i] = v[i];
        return m;
    }
    /* the heights of the block rows and the widths of the block columns */
    int *h = arena_alloc((size_t)rows * sizeof *h);
    int total_w = 0, total_h = 0;
    for (int i = 0; i < rows; i++) {
        int w = 0;
        h[i] = -1;
        for (int j = 0; j < cols; j++) {
            int r = 1, c = 1;
            Val *x = v[i * cols + j];
            mat_shape(x, &r, &c);
            if (h[i] < 0)
                h[i] = r;
            else if (r != h[i]) {
                diag_error(a->args[i]->args[j]->loc, "the blocks of row %d of the matrix have different heights: %d and %d", i + 1, h[i], r);
                lc->failed = 1;
                return NULL;
            }
            w += c;
        }
        if (i == 0)
            total_w = w;
        else if (w != total_w) {
            diag_error(a->args[i]->loc, "the rows of the matrix have different widths: row %d is %d wide, row 1 is %d", i + 1, w, total_w);
            lc->failed = 1;
            return NULL;
        }
        total_h += h[i];
    }
    if ((long)total_h * total_w > MAT_MAX_ELEMENTS) {
        diag_error(a->loc, "expression too large");
        lc->failed = 1;
        return NULL;
    }
    Val *m = total_w == 1 && arrays ? val_array(total_h) : val_matrix(total_h, total_w);
    int top = 0;
    for (int i = 0; i < rows; i++) {
        int left = 0;
        for (int j = 0; j < cols; j++) {
            Val *x = v[i * cols + j];
            int r = 1, c = 1;
            int blk = mat_shape(x, &r, &c);
            for (int p = 0; p < r; p++)
                for (int q = 0; q < c; q++)
                    m->el[(top + p) * total_w + left + q] = blk ? mat_at(x, p, q) : x;
            left += c;
        }
        top += h[i];
    }
    return m;
}

/* ---- the entry point ---- */

static Val *value_node(Eval *ev, Ast *a, LowerCtx *lc);

static int same_level(int op, int top)
{
    return (top == '+' || top == '-') ? (op == '+' || op == '-') : (op == '*' || op == '/');
}

/* A chain of operators of one precedence level, `a - b + c` or `a/b*c`: the parser's
 * left-nested binary tree of it is one level of nesting (language.md 0.12), so its operands
 * are evaluated in a loop, left to right, at the depth of the chain. A sum or product of
 * scalars is built at once (ex_addv, ex_mulv): a sum of 20,000 terms built term by term
 * would make 20,000 sums of growing length. Every operand is evaluated, so that each
 * unknown name is reported, before the chain fails. */
static Val *chain_value(Eval *ev, Ast *a, LowerCtx *lc)
{
    PtrVec spine = {0};         /* BIN nodes, outermost first */
    Ast *x = a;
    while (x->kind == AST_BIN && same_level(x->op, a->op)) {
        vec_push(&spine, x);
        x = x->a;
    }
    int n = spine.n + 1;
    Ast **terms = arena_alloc((size_t)n * sizeof *terms);
    Ast **ops = arena_alloc((size_t)n * sizeof *ops);      /* ops[i]: the node of operand i, i >= 1 */
    Val **vals = arena_alloc((size_t)n * sizeof *vals);
    terms[0] = x;
    ops[0] = NULL;
    for (int i = 1; i < n; i++) {
        ops[i] = spine.v[n - 1 - i];
        terms[i] = ops[i]->b;
    }
    int ok = 1, scalars = 1;
    for (int i = 0; i < n; i++) {
        vals[i] = ev_value(ev, terms[i], lc);
        if (!vals[i])
            ok = 0;
        else if (vals[i]->kind != V_SCALAR)
            scalars = 0;
    }
    if (!ok)
        return NULL;
    int sum = a->op == '+' || a->op == '-';
    if (sum)
        dims_sum(a, n, terms, vals);
    if (scalars && n > 2) {
        Ex **t = arena_alloc((size_t)n * sizeof *t);
        t[0] = vals[0]->s;
        for (int i = 1; i < n; i++) {
            Ex *y = vals[i]->s;
            if (ops[i]->op == '/' && ex_is_zero(y)) {
                diag_error(terms[i]->loc, "division by zero in a constant expression");
                lc->failed = 1;
                return NULL;
            }
            t[i] = ops[i]->op == '-' ? ex_neg(y) : ops[i]->op == '/' ? ex_powi(y, -1) : y;
        }
        Ex *r = sum ? ex_addv(n, t) : ex_mulv(n, t);
        if (ex_overflowed()) {
            ex_clear_overflow();
            diag_error(a->loc, "number too large for exact arithmetic");
            lc->failed = 1;
            return NULL;
        }
        return val_scalar(r);
    }
    Val *acc = vals[0];
    for (int i = 1; i < n && acc; i++)
        acc = binary(ev, ops[i], acc, vals[i], lc);
    return acc;
}

/* language.md 0.12: an expression nested more than 10000 levels deep is too large (a chain
 * of one precedence level is one level, chain_value); one report per expression */
enum { MAX_DEPTH = 10000 };
static int depth;

Val *ev_value(Eval *ev, Ast *a, LowerCtx *lc)
{
    if (depth >= MAX_DEPTH) {
        if (!lc->failed)
            diag_error(a->loc, "expression too large");
        lc->failed = 1;
        return NULL;
    }
    depth++;
    Val *v = value_node(ev, a, lc);
    depth--;
    if (ex_overflowed()) {
        /* language.md 0.4: a rational beyond 64 bits anywhere below (Expand's coefficients,
         * a derivative's, ...) went on as a float; reported at the innermost expression */
        ex_clear_overflow();
        diag_error(a->loc, "number too large for exact arithmetic");
        lc->failed = 1;
        return NULL;
    }
    if (ex_budget_spent()) {
        /* the node limit: reported where the expansion went over it (eval.c, over_limit) */
        if (!ev->too_large)
            diag_error(a->loc, "expression too large");
        ev->too_large = 1;
        lc->failed = 1;
        return NULL;
    }
    return v;
}

static Val *value_node(Eval *ev, Ast *a, LowerCtx *lc)
{
    switch (a->kind) {
    case AST_NUM: {
        Ex *e = ev_lower_number(a);
        if (!e) {
            diag_error(a->loc, "number too large for exact arithmetic");
            lc->failed = 1;
            return NULL;
        }
        return val_scalar(e);
    }
    case AST_NAME:
        if (a->suffix == 1)
            return vector_name(ev, a, lc);
        if (a->suffix == 2) {
            Ent *e = ev_lookup(ev, arena_printf("%s>>", a->text));
            if (e && e->kind == E_DYAD)
                return e->val;
            if (mech && a->text) {
                /* I_B_Bcm>>: the inertia dyadic of a body about its mass centre */
                Ent *x, *y;
                if (strncmp(a->text, "I_", 2) == 0 && split2(ev, a->text + 2, &x, &y) == 1 && x->kind == E_FRAME &&
                    y->kind == E_POINT && x->frame->body) {
                    if (!x->frame->inertia) {
                        diag_error(a->loc, "'%s' has no inertia; use %s.SetInertia(...) first", x->name, x->name);
                        lc->failed = 1;
                        return NULL;
                    }
                    return val_dyad(x->frame->inertia);
                }
            }
            diag_error(a->loc, "'%s>>' is not declared", a->text);
            lc->failed = 1;
            return NULL;
        }
        return scalar_or_object(ev, a, lc);
    case AST_MARK:
        if (a->a->kind == AST_NAME && !a->a->suffix) {
            Ex *e = ev_name_value(ev, a->a, a->marks, lc);
            return e ? val_scalar(e) : NULL;
        }
        {
            Val *v = ev_value(ev, a->a, lc);
            if (!v)
                return NULL;
            if (v->kind != V_SCALAR) {
                diag_error(a->loc, "Dt of a vector needs a frame: Dt(v>, N)");
                lc->failed = 1;
                return NULL;
            }
            Ex *e = v->s;
            for (int k = 0; k < a->marks; k++)
                e = ev_apply_defs(ev, ex_dt(e));
            return val_scalar(e);
        }
    case AST_NEG: {
        Val *v = ev_value(ev, a->a, lc);
        if (!v)
            return NULL;
        Ast m = *a;
        m.op = '*';
        m.kind = AST_BIN;
        return binary(ev, &m, val_scalar(ex_int(-1)), v, lc);
    }
    case AST_POS:
        return ev_value(ev, a->a, lc);
    case AST_BIN: {
        if (a->op != '^')
            return chain_value(ev, a, lc);
        Val *x = ev_value(ev, a->a, lc);
        Val *y = ev_value(ev, a->b, lc);
        if (!x || !y)
            return NULL;
        return binary(ev, a, x, y, lc);
    }
    case AST_CALL:
        return ev->calls->call(ev, a, lc);          /* the command table (cmd_table.c) */
    case AST_METHOD:
        return ev->calls->method(ev, a, lc);
    case AST_INDEX:
        return index_expr(ev, a, lc);
    case AST_MATRIX:
        return matrix_literal(ev, a, lc);
    case AST_ZEROVEC:
        return val_vector(vec_zero());
    case AST_ZERODYAD:
        return val_dyad(dyad_zero());
    case AST_UNITDYAD:
        if (!need_newtonian(a, lc))
            return NULL;
        return val_dyad(dyad_unit());
    case AST_RANGE:
        diag_error(a->loc, "'range outside a declaration' is not supported by this version of mgc");
        lc->failed = 1;
        return NULL;
    case AST_ROW:
        break;
    case AST_EQ:
        diag_error(a->name_loc, "'=' is not allowed here");
        lc->failed = 1;
        return NULL;
    case AST_SPAN:
        diag_error(a->loc, "a range is not allowed here");
        lc->failed = 1;
        return NULL;
    case AST_UNIT:
        diag_error(a->unit->loc, "a unit may only follow a numeric value");
        lc->failed = 1;
        return NULL;
    }
    diag_error(a->loc, "unexpected expression");
    lc->failed = 1;
    return NULL;
}
