/* numeric/linalg.h - dense numeric linear algebra for mgc at compile time (language.md 0.9):
 * GetEigen (eigenvalues and eigenvectors), the numeric GetInverse beyond 3x3, and the
 * determinant, by LAPACK through its C interface LAPACKE (Debian's liblapacke-dev).
 *
 * A leaf module like units/: it knows nothing of expressions; the caller hands it numbers.
 * Matrices are n x n, row-major (A[i*n + j] is row i, column j), n >= 1.  Only mgc links it
 * (libmgrt does not, so the generated programs do not need LAPACK). */
#ifndef MGC_NUMERIC_LINALG_H
#define MGC_NUMERIC_LINALG_H

enum MgnumStatus {
    MGNUM_OK = 0,
    MGNUM_COMPLEX_VECTORS,     /* mgnum_eigen: eigenvectors asked for, some eigenvalue complex */
    MGNUM_SINGULAR,            /* mgnum_inverse: `the matrix is singular` */
    MGNUM_NOT_FINITE,          /* an element of A is NaN or infinite */
    MGNUM_NO_CONVERGENCE,      /* LAPACK's QR iteration did not converge (info > 0) */
    MGNUM_NO_MEMORY
};

/* The reciprocal condition number below which mgnum_inverse calls a matrix singular: LAPACK's
 * estimate (dgecon, 1-norm) for the matrix equilibrated by powers of 2 (dgeequb). */
#define MGNUM_SINGULAR_RCOND 1e-13

/* The eigenvalues of A, re[k] + i im[k] for k = 0 .. n-1, in the order of language.md 0.9:
 * increasing real part, then increasing imaginary part.  Real parts within 1E-12 * max_k |l_k|
 * of the smallest real part of their group count as equal (groups formed from the smallest real
 * part up); inside a group the order is by imaginary part, then by real part.  A complex pair
 * is therefore (a, -b) then (a, +b).  *all_real is 1 when every im[k] is 0.
 *   A symmetric A (a_ij == a_ji exactly) uses dsyev: the eigenvalues are real and, with V, the
 *   eigenvectors orthonormal.  Any other A uses dgeev (balanced, Hessenberg QR).
 *   V: NULL, or n*n doubles; when every eigenvalue is real, column k of V (V[i*n + k]) is a unit
 *   eigenvector of eigenvalue k whose element of largest magnitude is positive (the first one,
 *   in row order, within 1E-9 relative of the largest magnitude, so that rounding cannot flip
 *   (1, -1)/sqrt(2)).  When some eigenvalue is complex, V is not written and the result is
 *   MGNUM_COMPLEX_VECTORS (re, im and *all_real are written).
 * MGNUM_OK, MGNUM_COMPLEX_VECTORS, MGNUM_NOT_FINITE, MGNUM_NO_CONVERGENCE or MGNUM_NO_MEMORY. */
int mgnum_eigen(int n, const double *A, double *re, double *im, int *all_real, double *V);

/* inv (n*n, may be A itself) = the inverse of A, by LU with partial pivoting (dgetrf, dgetri) of
 * A equilibrated by rows and columns with powers of 2 (dgeequb: exact, so the scaling changes no
 * digit), then unscaled.  Singular when a row or column is zero, a pivot is exactly 0, or the
 * estimated reciprocal condition number of the equilibrated matrix is below MGNUM_SINGULAR_RCOND.
 * rcond: NULL, or receives that estimate (0 for an exactly singular matrix).
 * MGNUM_OK, MGNUM_SINGULAR (inv not written), MGNUM_NOT_FINITE or MGNUM_NO_MEMORY. */
int mgnum_inverse(int n, const double *A, double *inv, double *rcond);

/* *det = the determinant of A, the product of the pivots of its LU factorization (dgetrf) with
 * the sign of the row exchanges; 0 when a pivot is exactly 0; may overflow to +-inf.
 * MGNUM_OK, MGNUM_NOT_FINITE or MGNUM_NO_MEMORY. */
int mgnum_det(int n, const double *A, double *det);

#endif
