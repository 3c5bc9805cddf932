/* eval/matrix.c - the algebra of matrix values (language.md 0.9): shapes, products, sums,
 * transposes, identity and zero matrices, blocks of rows and columns, determinants and
 * symbolic inverses.  Values only: the syntax (indices, literals, calls) is value.c's and
 * cmd_matrix.c's. */
#include "matrix.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static Val *scalar(Ex *s)
{
    Val *v = arena_alloc(sizeof *v);
    v->kind = V_SCALAR;
    v->s = s;
    return v;
}

static Val *vector(Vec *x)
{
    Val *v = arena_alloc(sizeof *v);
    v->kind = V_VECTOR;
    v->v = x;
    return v;
}

Val *mat_new(int rows, int cols)
{
    Val *v = arena_alloc(sizeof *v);
    v->kind = V_MATRIX;
    v->rows = rows;
    v->cols = cols;
    v->el = arena_alloc(((size_t)rows * (size_t)cols + 1) * sizeof *v->el);
    return v;
}

int mat_is(const Val *v) { return v && (v->kind == V_MATRIX || v->kind == V_ARRAY); }

int mat_shape(const Val *v, int *rows, int *cols)
{
    if (!mat_is(v))
        return 0;
    *rows = v->rows;
    *cols = v->kind == V_ARRAY ? 1 : v->cols;
    return 1;
}

Val *mat_at(const Val *v, int i, int j)
{
    return v->kind == V_ARRAY ? v->el[i] : v->el[i * v->cols + j];
}

const char *mat_desc(const Val *v)
{
    if (v->kind == V_ARRAY)
        return arena_printf("an array of length %d", v->rows);
    return arena_printf("a %dx%d matrix", v->rows, v->cols);
}

Val *mat_simplify_1x1(Val *m)
{
    int r, c;
    if (mat_shape(m, &r, &c) && r == 1 && c == 1 && m->el[0])
        return m->el[0];
    return m;
}

/* ---- products and sums ---- */

static const char *el_desc(const Val *a)
{
    return !a ? "nothing" : a->kind == V_SCALAR ? "a scalar" : a->kind == V_VECTOR ? "a vector" : "another value";
}

/* the kinds of elements a product takes: a scalar times a scalar or a vector */
static int product_ok(const Val *a, const Val *b)
{
    if (!a || !b)
        return 0;
    if (a->kind == V_SCALAR)
        return b->kind == V_SCALAR || b->kind == V_VECTOR;
    return a->kind == V_VECTOR && b->kind == V_SCALAR;
}

Val *mat_mul(Val *x, Val *y, Loc loc, LowerCtx *lc)
{
    int xr, xc, yr, yc;
    if (!mat_shape(x, &xr, &xc) || !mat_shape(y, &yr, &yc))
        unreachable();
    if (xc != yr) {
        diag_error(loc, "cannot multiply a %dx%d matrix by a %dx%d matrix", xr, xc, yr, yc);
        lc->failed = 1;
        return NULL;
    }
    if ((long)xr * yc > MAT_MAX_ELEMENTS) {
        diag_error(loc, "expression too large");
        lc->failed = 1;
        return NULL;
    }
    Val *r = mat_new(xr, yc);
    Ex **terms = arena_alloc(((size_t)xc + 1) * sizeof *terms);
    for (int i = 0; i < xr; i++)
        for (int j = 0; j < yc; j++) {
            int n = 0, vec = 0;
            Vec *acc = NULL;
            for (int k = 0; k < xc; k++) {
                Val *a = mat_at(x, i, k), *b = mat_at(y, k, j);
                if (!product_ok(a, b)) {
                    diag_error(loc, "a matrix product takes scalars, or vectors times scalars; element [%d,%d] is %s times %s",
                               i + 1, j + 1, el_desc(a), el_desc(b));
                    lc->failed = 1;
                    return NULL;
                }
                if (a->kind == V_SCALAR && b->kind == V_SCALAR) {
                    if (!ex_is_zero(a->s) && !ex_is_zero(b->s))
                        terms[n++] = ex_mul(a->s, b->s);
                    continue;
                }
                vec++;
                Vec *p = a->kind == V_VECTOR ? vec_scale(a->v, b->s) : vec_scale(b->v, a->s);
                acc = acc ? vec_add(acc, p) : p;
            }
            if (vec && vec != xc) {
                diag_error(loc, "a matrix product cannot add a scalar to a vector (element [%d,%d])", i + 1, j + 1);
                lc->failed = 1;
                return NULL;
            }
            r->el[i * yc + j] = vec ? vector(acc) : scalar(n == 0 ? ex_zero : n == 1 ? terms[0] : ex_addv(n, terms));
        }
    return mat_simplify_1x1(r);
}

Val *mat_addsub(int op, Val *x, Val *y, Loc loc, LowerCtx *lc)
{
    int xr, xc, yr, yc;
    if (!mat_shape(x, &xr, &xc) || !mat_shape(y, &yr, &yc))
        unreachable();
    const char *verb = op == '+' ? "add" : "subtract";
    if (xr != yr || xc != yc) {
        if (x->kind == V_ARRAY && y->kind == V_ARRAY)
            diag_error(loc, "arrays of length %d and %d cannot be %s", xr, yr, op == '+' ? "added" : "subtracted");
        else
            diag_error(loc, "cannot %s a %dx%d matrix and a %dx%d matrix", verb, xr, xc, yr, yc);
        lc->failed = 1;
        return NULL;
    }
    int arr = x->kind == V_ARRAY && y->kind == V_ARRAY;
    Val *r = arr ? NULL : mat_new(xr, xc);
    if (arr) {
        r = arena_alloc(sizeof *r);
        r->kind = V_ARRAY;
        r->rows = xr;
        r->el = arena_alloc(((size_t)xr + 1) * sizeof *r->el);
    }
    for (int i = 0; i < xr; i++)
        for (int j = 0; j < xc; j++) {
            Val *a = mat_at(x, i, j), *b = mat_at(y, i, j), *s = NULL;
            if (a && b && a->kind == V_SCALAR && b->kind == V_SCALAR)
                s = scalar(op == '+' ? ex_add(a->s, b->s) : ex_sub(a->s, b->s));
            else if (a && b && a->kind == V_VECTOR && b->kind == V_VECTOR)
                s = vector(op == '+' ? vec_add(a->v, b->v) : vec_sub(a->v, b->v));
            if (!s) {
                diag_error(loc, "cannot %s %s and %s (element [%d,%d])", verb, el_desc(a), el_desc(b), i + 1, j + 1);
                lc->failed = 1;
                return NULL;
            }
            r->el[i * xc + j] = s;
        }
    return r;
}

Val *mat_transpose(Val *m)
{
    int r, c;
    if (!mat_shape(m, &r, &c))
        unreachable();
    Val *t = mat_new(c, r);
    for (int i = 0; i < r; i++)
        for (int j = 0; j < c; j++)
            t->el[j * r + i] = mat_at(m, i, j);
    return t;
}

Val *mat_identity(int rows, int cols)
{
    Val *m = mat_new(rows, cols), *one = scalar(ex_one), *zero = scalar(ex_zero);
    for (int i = 0; i < rows; i++)
        for (int j = 0; j < cols; j++)
            m->el[i * cols + j] = i == j ? one : zero;
    return m;
}

Val *mat_zero(int rows, int cols)
{
    Val *m = mat_new(rows, cols);
    Val *z = scalar(ex_zero);
    for (int i = 0; i < rows * cols; i++)
        m->el[i] = z;
    return m;
}

Val *mat_select(const Val *m, int nr, const int *r, int nc, const int *c)
{
    Val *s = mat_new(nr, nc);
    for (int i = 0; i < nr; i++)
        for (int j = 0; j < nc; j++)
            s->el[i * nc + j] = mat_at(m, r[i], c[j]);
    return s;
}

/* ---- determinants and inverses ---- */

static int popcount(size_t s)
{
    int k = 0;
    for (; s; s &= s - 1)
        k++;
    return k;
}

/* det of the n x n matrix a (row-major Ex*): minor[C] is the determinant of the last |C| rows
 * with the columns in the set C, from the empty set up (Laplace's expansion along the top row
 * of each minor), so that each minor is formed once */
static Ex *det_of(int n, Ex **a)
{
    if (n == 1)
        return a[0];
    if (n == 2)
        return ex_sub(ex_mul(a[0], a[3]), ex_mul(a[1], a[2]));
    size_t nsets = (size_t)1 << n;
    Ex **minor = arena_alloc(nsets * sizeof *minor);
    Ex **terms = arena_alloc(((size_t)n + 1) * sizeof *terms);
    minor[0] = ex_one;
    for (int size = 1; size <= n; size++) {
        int row = n - size;
        for (size_t set = 1; set < nsets; set++) {
            if (popcount(set) != size)
                continue;
            if (size == n && set != nsets - 1)
                continue;
            int nt = 0, pos = 0;
            for (int j = 0; j < n; j++) {
                if (!(set & ((size_t)1 << j)))
                    continue;
                Ex *x = a[row * n + j], *sub = minor[set & ~((size_t)1 << j)];
                if (!ex_is_zero(x) && !ex_is_zero(sub)) {
                    Ex *t = ex_mul(x, sub);
                    terms[nt++] = pos % 2 ? ex_neg(t) : t;
                }
                pos++;
            }
            minor[set] = nt == 0 ? ex_zero : nt == 1 ? terms[0] : ex_addv(nt, terms);
        }
    }
    return minor[nsets - 1];
}

static Ex **scalars_of(const Val *m, int n)
{
    Ex **a = arena_alloc(((size_t)n * (size_t)n + 1) * sizeof *a);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            Val *e = mat_at(m, i, j);
            if (!e || e->kind != V_SCALAR)
                return NULL;
            a[i * n + j] = e->s;
        }
    return a;
}

Ex *mat_det(const Val *m)
{
    int r, c;
    if (!mat_shape(m, &r, &c) || r != c || r > MAT_DET_MAX_SYMBOLIC)
        unreachable();
    Ex **a = scalars_of(m, r);
    return a ? det_of(r, a) : NULL;
}

Val *mat_inverse_symbolic(const Val *m, int *singular)
{
    int n, c;
    *singular = 0;
    if (!mat_shape(m, &n, &c) || n != c || n > 3)
        unreachable();
    Ex **a = scalars_of(m, n);
    if (!a)
        return NULL;
    Ex *det = det_of(n, a);
    if (ex_is_zero(det)) {
        *singular = 1;
        return NULL;
    }
    Val *inv = mat_new(n, n);
    if (n == 1) {
        inv->el[0] = scalar(ex_powi(a[0], -1));
        return inv;
    }
    Ex *sub[4];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            /* inv[i][j] = (-1)^(i+j) * minor(j, i) / det */
            int k = 0;
            for (int p = 0; p < n; p++)
                for (int q = 0; q < n; q++)
                    if (p != j && q != i)
                        sub[k++] = a[p * n + q];
            Ex *cof = det_of(n - 1, sub);
            if ((i + j) % 2)
                cof = ex_neg(cof);
            inv->el[i * n + j] = scalar(ex_div(cof, det));
        }
    return inv;
}
