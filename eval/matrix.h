/* eval/matrix.h - the algebra of matrix values (language.md 0.9): an array is a column, a scalar
 * or a vector a 1x1 block; products, sums, transposes, blocks, determinants and symbolic
 * inverses.  Below value.c: it knows values, not syntax, and reports at the location it is
 * given (lc->failed set).  Elements are scalars, or vectors where a vector times a scalar is
 * meant (a matrix of vectors times a matrix of scalars, 0.9). */
#ifndef MGC_EVAL_MATRIX_H
#define MGC_EVAL_MATRIX_H

#include "eval_int.h"

/* the most elements a matrix that mgc builds may have (language.md 0.12: a larger one is
 * `expression too large`) */
enum { MAT_MAX_ELEMENTS = 1000000 };

Val *mat_new(int rows, int cols);                   /* a V_MATRIX, elements to fill */
int  mat_is(const Val *v);                          /* a matrix or an array */
/* the shape of a matrix (rows x cols) or an array (n x 1); 0 for any other value */
int  mat_shape(const Val *v, int *rows, int *cols);
Val *mat_at(const Val *v, int i, int j);            /* element [i, j], 0-based, of a matrix or array */
/* "a 2x3 matrix", "an array of length 3" (for messages) */
const char *mat_desc(const Val *v);
/* a 1x1 result as its element, else m */
Val *mat_simplify_1x1(Val *m);

/* x * y, the matrix product (arrays are columns); `cannot multiply a 2x3 matrix by a 2x2
 * matrix` at loc when the inner sizes differ.  A 1x1 product is its element. */
Val *mat_mul(Val *x, Val *y, Loc loc, LowerCtx *lc);
/* x + y or x - y (op '+' or '-'), element by element, of equal shapes */
Val *mat_addsub(int op, Val *x, Val *y, Loc loc, LowerCtx *lc);
Val *mat_transpose(Val *m);                         /* of a matrix or array (an array gives a row) */
Val *mat_identity(int rows, int cols);
Val *mat_zero(int rows, int cols);
/* the matrix of rows r[0..nr-1] and columns c[0..nc-1] (0-based) of m */
Val *mat_select(const Val *m, int nr, const int *r, int nc, const int *c);

/* the determinant of a square matrix of scalars, by expansion in minors (each minor once:
 * n*2^(n-1) products); NULL when some element is not a scalar */
Ex *mat_det(const Val *m);
enum { MAT_DET_MAX_SYMBOLIC = 12 };                 /* the largest n of mat_det */
/* the inverse of a square matrix of scalars up to 3x3, adjugate over determinant; NULL with
 * *singular = 1 when the determinant is exactly 0 */
Val *mat_inverse_symbolic(const Val *m, int *singular);

#endif
