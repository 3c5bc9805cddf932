/* eval/cmd_matrix.c - the matrix functions of language.md 0.9: GetTranspose, GetDeterminant,
 * GetTrace, GetInverse (symbolic up to 3x3, numeric beyond), GetElement, GetRows, GetColumns,
 * GetIdentityMatrix, GetZeroMatrix, GetDiagonalMatrix and GetEigen (numbers at compile time,
 * numeric/linalg.c).  The algebra itself is eval/matrix.c; an array is a column throughout. */
#include "cmd_matrix.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "ctval.h"
#include "linalg.h"
#include "matrix.h"

/* ---- arguments ---- */

/* a matrix argument (an array is a column; a scalar is 1x1 where scalars is set) */
static Val *matrix_arg(Eval *ev, Ast *a, const Cmd *c, int scalars, LowerCtx *lc)
{
    Val *v = cmd_arg(ev, a, lc);
    if (!v)
        return NULL;
    if (mat_is(v))
        return v;
    if (scalars && v->kind == V_SCALAR) {
        Val *m = mat_new(1, 1);
        m->el[0] = v;
        return m;
    }
    diag_error(a->loc, "%s expects a matrix, got %s", c->name, val_kind_name(v->kind));
    lc->failed = 1;
    return NULL;
}

/* a square matrix argument of scalars: its size in *n */
static Val *square_arg(Eval *ev, Ast *a, const Cmd *c, int *n, LowerCtx *lc)
{
    Val *m = matrix_arg(ev, a, c, 1, lc);
    int r, k;
    if (!m)
        return NULL;
    mat_shape(m, &r, &k);
    if (r != k) {
        diag_error(a->loc, "%s expects a square matrix, not %s", c->name, mat_desc(m));
        lc->failed = 1;
        return NULL;
    }
    for (int i = 0; i < r * k; i++) {
        Val *e = m->el[i];
        if (!e || e->kind != V_SCALAR) {
            diag_error(a->loc, "%s expects a matrix of scalars; element [%d,%d] is %s", c->name, i / r + 1, i % r + 1,
                       e ? val_kind_name(e->kind) : "unassigned");
            lc->failed = 1;
            return NULL;
        }
    }
    *n = r;
    return m;
}

/* a size argument of GetIdentityMatrix, GetZeroMatrix, GetDiagonalMatrix: a positive integer */
static int size_arg(Eval *ev, Ast *a, const Cmd *c, int *out, LowerCtx *lc)
{
    Ex *e = ev_lower(ev, a, lc);
    int64_t v;
    if (!e)
        return 0;
    if (!ex_is_int(e, &v) || v < 1) {
        diag_error(a->loc, "%s expects a positive integer size, not '%s'", c->name, ast_source_text(a->loc));
        lc->failed = 1;
        return 0;
    }
    if (v > MAT_MAX_ELEMENTS) {
        diag_error(a->loc, "expression too large");
        lc->failed = 1;
        return 0;
    }
    *out = (int)v;
    return 1;
}

static int sizes_fit(Ast *a, int rows, int cols, LowerCtx *lc)
{
    if ((long)rows * cols <= MAT_MAX_ELEMENTS)
        return 1;
    diag_error(a->loc, "expression too large");
    lc->failed = 1;
    return 0;
}

/* the numbers of a square matrix of scalars at compile time (language.md 7.7, "Values at compile
 * time": eval/ctval.c, whose sources of the numbers are kept for its warning), row-major; NULL,
 * after `'k' has no value; WHO needs numbers` when who is given */
static double *numbers_of(Eval *ev, Val *m, int n, Ast *at, const char *who, LowerCtx *lc)
{
    double *x = arena_alloc(((size_t)n * (size_t)n + 1) * sizeof *x);
    CtEnv *c = ct_begin(ev);
    for (int i = 0; i < n * n; i++) {
        if (!ct_eval(c, m->el[i]->s, &x[i])) {
            if (who) {
                const char *missing = ct_missing(c);
                diag_error(at->loc, "'%s' has no value; %s needs numbers", missing ? missing : "?", who);
                lc->failed = 1;
            }
            ct_end(c, 0);
            return NULL;
        }
        if (!isfinite(x[i])) {
            if (who) {
                diag_error(at->loc, "element [%d,%d] of the matrix is not a finite number", i / n + 1, i % n + 1);
                lc->failed = 1;
            }
            ct_end(c, 0);
            return NULL;
        }
    }
    ct_end(c, 1);
    return x;
}

static Ex *number(double v) { return ex_float(v == 0 ? 0.0 : v, NULL); }   /* no -0 */

/* ---- the functions ---- */

Val *cmd_transpose(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    Val *m = cmd_arg(ev, a->args[0], lc);
    if (!m)
        return NULL;
    if (m->kind == V_SCALAR)
        return m;
    if (!mat_is(m)) {
        diag_error(a->args[0]->loc, "%s expects a matrix, got %s", c->name, val_kind_name(m->kind));
        lc->failed = 1;
        return NULL;
    }
    return mat_simplify_1x1(mat_transpose(m));
}

/* GetDeterminant (variant 0), GetTrace (1) */
Val *cmd_det_trace(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    int n;
    Val *m = square_arg(ev, a->args[0], c, &n, lc);
    if (!m)
        return NULL;
    if (c->variant == 1) {
        Ex **d = arena_alloc((size_t)n * sizeof *d);
        for (int i = 0; i < n; i++)
            d[i] = mat_at(m, i, i)->s;
        return val_scalar(n == 1 ? d[0] : ex_addv(n, d));
    }
    if (n <= MAT_DET_MAX_SYMBOLIC)
        return val_scalar(mat_det(m));
    double *x = numbers_of(ev, m, n, a->args[0], NULL, lc), det;
    if (!x) {
        diag_error(a->args[0]->loc, "GetDeterminant of a symbolic %dx%d matrix is not supported", n, n);
        lc->failed = 1;
        return NULL;
    }
    if (mgnum_det(n, x, &det) != MGNUM_OK) {
        diag_error(a->args[0]->loc, "the determinant of the matrix could not be computed");
        lc->failed = 1;
        return NULL;
    }
    return val_scalar(number(det));
}

/* GetInverse: adjugate over determinant up to 3x3; beyond, the numeric inverse of the matrix's
 * numbers (numeric/linalg.c).  A 3x3 or smaller matrix of plain numbers with a float among them
 * is also tested for singularity numerically (its rounded determinant is seldom exactly 0). */
Val *cmd_inverse(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    int n;
    Val *m = square_arg(ev, a->args[0], c, &n, lc);
    if (!m)
        return NULL;
    if (n <= 3) {
        int plain = 1, flt = 0;
        for (int i = 0; i < n * n; i++) {
            Ex *e = m->el[i]->s;
            plain &= e->kind == EX_NUM;
            flt |= e->kind == EX_NUM && e->u.num.flt;
        }
        double *x = plain && flt ? numbers_of(ev, m, n, a->args[0], NULL, lc) : NULL;
        int singular = 0;
        Val *inv = NULL;
        if (x && mgnum_inverse(n, x, x, NULL) == MGNUM_SINGULAR)
            singular = 1;
        else
            inv = mat_inverse_symbolic(m, &singular);
        if (singular) {
            diag_error(a->args[0]->loc, "the matrix is singular");
            lc->failed = 1;
            return NULL;
        }
        return mat_simplify_1x1(inv);
    }
    double *x = numbers_of(ev, m, n, a->args[0], NULL, lc);
    if (!x) {
        diag_error(a->args[0]->loc, "GetInverse of a symbolic %dx%d matrix is not supported; use Solve", n, n);
        lc->failed = 1;
        return NULL;
    }
    int st = mgnum_inverse(n, x, x, NULL);
    if (st != MGNUM_OK) {
        diag_error(a->args[0]->loc, st == MGNUM_SINGULAR ? "the matrix is singular" : "the inverse of the matrix could not be computed");
        lc->failed = 1;
        return NULL;
    }
    Val *inv = mat_new(n, n);
    for (int i = 0; i < n * n; i++)
        inv->el[i] = val_scalar(number(x[i]));
    return inv;
}

/* GetElement( M, i, j ), GetElement( a, i ), and their blocks with ranges */
Val *cmd_element(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    Val *m = matrix_arg(ev, a->args[0], c, 0, lc);
    if (!m)
        return NULL;
    return ev_select(ev, m, a, a->args + 1, a->nargs - 1, lc);
}

/* GetRows (variant 0), GetColumns (1): the count, or the matrix of the listed rows (columns) */
Val *cmd_rows_cols(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    int cols = c->variant == 1;
    Val *m = matrix_arg(ev, a->args[0], c, 1, lc);
    int nr, nc;
    if (!m)
        return NULL;
    mat_shape(m, &nr, &nc);
    if (a->nargs == 1)
        return val_scalar(ex_int(cols ? nc : nr));
    int n = cols ? nc : nr;
    PtrVec pick = {0};
    for (int i = 1; i < a->nargs; i++) {
        int lo, hi;
        if (!ev_index_range(ev, a->args[i], n, &lo, &hi, lc))
            return NULL;
        if (hi > n) {
            diag_error(a->args[i]->loc, "%s %d is past the end of %s", cols ? "column" : "row", hi, mat_desc(m));
            lc->failed = 1;
            return NULL;
        }
        if (!sizes_fit(a, pick.n + hi - lo + 1, cols ? nr : nc, lc))
            return NULL;
        for (int k = lo; k <= hi; k++)
            vec_push(&pick, (void *)(intptr_t)(k - 1));
    }
    int *sel = arena_alloc((size_t)(pick.n + 1) * sizeof *sel), *all = arena_alloc((size_t)((cols ? nr : nc) + 1) * sizeof *all);
    for (int i = 0; i < pick.n; i++)
        sel[i] = (int)(intptr_t)pick.v[i];
    for (int i = 0; i < (cols ? nr : nc); i++)
        all[i] = i;
    Val *s = cols ? mat_select(m, nr, all, pick.n, sel) : mat_select(m, pick.n, sel, nc, all);
    return mat_simplify_1x1(s);
}

/* GetIdentityMatrix (variant 0), GetZeroMatrix (1): m x m, or m x n */
Val *cmd_identity_zero(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    int rows, cols;
    if (!size_arg(ev, a->args[0], c, &rows, lc))
        return NULL;
    cols = rows;
    if (a->nargs == 2 && !size_arg(ev, a->args[1], c, &cols, lc))
        return NULL;
    if (!sizes_fit(a, rows, cols, lc))
        return NULL;
    return c->variant == 0 ? mat_identity(rows, cols) : mat_zero(rows, cols);
}

/* GetDiagonalMatrix( a ): the square matrix with a on its diagonal (an array, a row or a
 * column); GetDiagonalMatrix( M ), M square: the column of its diagonal; GetDiagonalMatrix( m, x )
 * and GetDiagonalMatrix( m, n, x ): m x m and m x n with x on the diagonal */
Val *cmd_diagonal(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    if (a->nargs == 1) {
        Val *v = cmd_arg(ev, a->args[0], lc);
        int nr, nc;
        if (!v)
            return NULL;
        if (v->kind == V_SCALAR)
            return v;
        if (!mat_shape(v, &nr, &nc)) {
            diag_error(a->args[0]->loc, "%s expects an array, a row or a square matrix, got %s", c->name, val_kind_name(v->kind));
            lc->failed = 1;
            return NULL;
        }
        if (nr == nc) {             /* a square matrix: its diagonal, as a column */
            Val *d = mat_new(nr, 1);
            for (int i = 0; i < nr; i++)
                d->el[i] = mat_at(v, i, i);
            return mat_simplify_1x1(d);
        }
        if (nr != 1 && nc != 1) {
            diag_error(a->args[0]->loc, "%s expects an array, a row or a square matrix, not %s", c->name, mat_desc(v));
            lc->failed = 1;
            return NULL;
        }
        int n = nr * nc;
        if (!sizes_fit(a, n, n, lc))
            return NULL;
        Val *m = mat_zero(n, n);
        for (int i = 0; i < n; i++)
            m->el[i * n + i] = nr == 1 ? mat_at(v, 0, i) : mat_at(v, i, 0);
        return m;
    }
    int rows, cols;
    if (!size_arg(ev, a->args[0], c, &rows, lc))
        return NULL;
    cols = rows;
    if (a->nargs == 3 && !size_arg(ev, a->args[1], c, &cols, lc))
        return NULL;
    Val *x = cmd_arg(ev, a->args[a->nargs - 1], lc);
    if (!x)
        return NULL;
    if (x->kind != V_SCALAR) {
        diag_error(a->args[a->nargs - 1]->loc, "%s expects a scalar for the diagonal, got %s", c->name, val_kind_name(x->kind));
        lc->failed = 1;
        return NULL;
    }
    if (!sizes_fit(a, rows, cols, lc))
        return NULL;
    Val *m = mat_zero(rows, cols);
    for (int i = 0; i < rows && i < cols; i++)
        m->el[i * cols + i] = x;
    return m;
}

/* ---- GetEigen ---- */

/* the 3x3 matrix of a dyadic's measures, in the basis it is written in (the frame of its
 * first term; a dyadic of several frames is expressed in that one) */
static Val *dyadic_matrix(Dyad *d, Ast *at, LowerCtx *lc)
{
    Val *m = mat_zero(3, 3);
    if (d->n == 0)
        return m;
    Frame *f = d->t[0].f;
    int one = 1;
    for (int k = 0; k < d->n; k++)
        one &= d->t[k].f == f && d->t[k].g == f;
    if (!one && !dyad_express(d, f, &d))
        return cmd_fail(at->loc, lc);
    Ex *c[9] = {0};
    for (int k = 0; k < d->n; k++) {
        int i = d->t[k].i, j = d->t[k].j;
        c[i * 3 + j] = c[i * 3 + j] ? ex_add(c[i * 3 + j], d->t[k].c) : d->t[k].c;
    }
    for (int i = 0; i < 9; i++)
        if (c[i])
            m->el[i] = val_scalar(c[i]);
    return m;
}

/* the name that GetEigen( M, V ) assigns the eigenvectors to: V is an array name (a matrix),
 * replaced without a warning (GetEigen is called again at each value of a parameter) */
static Ent *vectors_name(Eval *ev, Ast *n, const Cmd *c, LowerCtx *lc)
{
    if (n->kind != AST_NAME || n->suffix) {
        diag_error(n->loc, "%s expects a name for the eigenvectors, not '%s'", c->name, ast_source_text(n->loc));
        lc->failed = 1;
        return NULL;
    }
    Ent *e = ev_lookup_in(ev, n->text, 0);
    if (e && e->kind != E_ARRAY && e->kind != E_FAILED) {
        diag_error(n->loc, "'%s' is already declared (as '%s' at line %d)", n->text, e->name, e->loc.line);
        lc->failed = 1;
        return NULL;
    }
    if (!e || e->kind == E_FAILED) {
        if (ev_reserved(ev, n->text, n->loc) || !(e = ev_declare(ev, n->text, n->loc, E_ARRAY))) {
            lc->failed = 1;
            return NULL;
        }
        e->kind = E_ARRAY;
    }
    return e;
}

/* GetEigen( M ) and GetEigen( M, V ) of a square matrix of numbers or of a dyadic: the
 * eigenvalues in the order of mgnum_eigen (a column when all are real, else rows of real and
 * imaginary parts), and with V the unit eigenvectors as V's columns */
Val *cmd_eigen(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)r;
    Val *v = cmd_arg(ev, a->args[0], lc);
    if (!v)
        return NULL;
    Ent *ve = NULL;
    Val *m;
    int n;
    if (v->kind == V_DYADIC) {
        if (!(m = dyadic_matrix(v->d, a->args[0], lc)))
            return NULL;
        n = 3;
    } else if (!mat_is(v) && v->kind != V_SCALAR) {
        diag_error(a->args[0]->loc, "%s expects a square matrix or a dyadic, got %s", c->name, val_kind_name(v->kind));
        lc->failed = 1;
        return NULL;
    } else if (!(m = square_arg(ev, a->args[0], c, &n, lc)))
        return NULL;
    double *x = numbers_of(ev, m, n, a->args[0], c->name, lc);
    if (!x)
        return NULL;
    if (a->nargs == 2 && !(ve = vectors_name(ev, a->args[1], c, lc)))
        return NULL;
    double *re = arena_alloc((size_t)n * sizeof *re), *im = arena_alloc((size_t)n * sizeof *im);
    double *V = ve ? arena_alloc((size_t)n * (size_t)n * sizeof *V) : NULL;
    int all_real = 0;
    int st = mgnum_eigen(n, x, re, im, &all_real, V);
    if (st == MGNUM_COMPLEX_VECTORS) {
        diag_error(a->args[1]->loc, "GetEigen with eigenvectors of complex eigenvalues is not supported");
        lc->failed = 1;
        return NULL;
    }
    if (st != MGNUM_OK) {
        diag_error(a->args[0]->loc, "the eigenvalues of the matrix could not be computed%s",
                   st == MGNUM_NOT_FINITE ? ": an element is not a finite number" : "");
        lc->failed = 1;
        return NULL;
    }
    if (ve) {
        Val *vm = mat_new(n, n);
        for (int i = 0; i < n * n; i++)
            vm->el[i] = val_scalar(number(V[i]));
        if (n == 1) {
            vm->kind = V_ARRAY;
            vm->cols = 0;
        }
        ve->val = vm;
        ve->def_line[0] = ev->cur ? ev->cur->line : 0;
        ev_respond(ev, ve->name, vm);
    }
    Val *out = mat_new(n, all_real ? 1 : 2);
    for (int k = 0; k < n; k++) {
        out->el[k * out->cols] = val_scalar(number(re[k]));
        if (!all_real)
            out->el[k * 2 + 1] = val_scalar(number(im[k]));
    }
    return mat_simplify_1x1(out);
}
