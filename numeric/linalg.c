/* numeric/linalg.c - GetEigen, the numeric GetInverse and the determinant by LAPACK
 * (numeric/linalg.h).  LAPACKE's row-major interface takes our layout as it is. */
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "linalg.h"

static int finite_matrix(int n, const double *A)
{
    for (size_t k = 0; k < (size_t)n * (size_t)n; k++)
        if (!isfinite(A[k]))
            return 0;
    return 1;
}

static int is_symmetric(int n, const double *A)
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < i; j++)
            if (A[i * n + j] != A[j * n + i])
                return 0;
    return 1;
}

/* {==== the order of the eigenvalues ==== */
typedef struct EigKey {
    double re, im;
    int k;                             /* LAPACK's index: the last key, and the eigenvector's column */
} EigKey;

static int by_re(const void *pa, const void *pb)
{
    const EigKey *a = pa, *b = pb;
    if (a->re != b->re)
        return a->re < b->re ? -1 : 1;
    if (a->im != b->im)
        return a->im < b->im ? -1 : 1;
    return (a->k > b->k) - (a->k < b->k);
}

static int by_im(const void *pa, const void *pb)
{
    const EigKey *a = pa, *b = pb;
    if (a->im != b->im)
        return a->im < b->im ? -1 : 1;
    return by_re(pa, pb);
}

/* sort the keys: by real part; then each group of real parts within tol of its first (smallest)
 * one by imaginary part */
static void order_eigenvalues(int n, EigKey *key)
{
    double big = 0;
    for (int k = 0; k < n; k++)
        if (hypot(key[k].re, key[k].im) > big)
            big = hypot(key[k].re, key[k].im);
    double tol = 1e-12 * big;
    qsort(key, (size_t)n, sizeof *key, by_re);
    for (int s = 0; s < n;) {
        int e = s + 1;
        while (e < n && key[e].re - key[s].re <= tol)
            e++;
        qsort(key + s, (size_t)(e - s), sizeof *key, by_im);
        s = e;
    }
}
/* }==== */

/* column k of the n x n W (row-major) into column c of V, with its element of largest magnitude
 * made positive (the first within 1E-9 relative of the largest) */
static void put_vector(int n, const double *W, int k, double *V, int c)
{
    double big = 0;
    for (int i = 0; i < n; i++)
        if (fabs(W[i * n + k]) > big)
            big = fabs(W[i * n + k]);
    int lead = 0;
    while (lead < n - 1 && !(fabs(W[lead * n + k]) >= (1 - 1e-9) * big))
        lead++;
    double sign = W[lead * n + k] < 0 ? -1 : 1;
    for (int i = 0; i < n; i++)
        V[i * n + c] = sign * W[i * n + k] + 0.0;   /* + 0.0: no -0 */
}

int mgnum_eigen(int n, const double *A, double *re, double *im, int *all_real, double *V)
{
    if (!finite_matrix(n, A))
        return MGNUM_NOT_FINITE;
    size_t nn = (size_t)n * (size_t)n;
    int sym = is_symmetric(n, A);
    /* a: the copy LAPACK overwrites (dsyev: with the eigenvectors); w: dgeev's vectors */
    double *a = malloc(sizeof(double) * (2 * nn + 2 * (size_t)n));
    EigKey *key = malloc(sizeof *key * (size_t)n);
    if (a == NULL || key == NULL) {
        free(a);
        free(key);
        return MGNUM_NO_MEMORY;
    }
    double *w = a + nn, *wr = w + nn, *wi = wr + n;
    memcpy(a, A, sizeof(double) * nn);
    lapack_int info;
    if (sym) {
        info = LAPACKE_dsyev(LAPACK_ROW_MAJOR, V ? 'V' : 'N', 'L', n, a, n, wr);
        for (int k = 0; k < n; k++)
            wi[k] = 0;
        memcpy(w, a, sizeof(double) * nn);
    } else {
        double dummy = 0;
        info = LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', V ? 'V' : 'N', n, a, n, wr, wi, &dummy, 1, V ? w : &dummy, n);
    }
    int rc = MGNUM_OK;
    if (info != 0) {
        rc = info > 0 ? MGNUM_NO_CONVERGENCE : MGNUM_NO_MEMORY;   /* < 0: a bad argument, or LAPACKE's own allocation */
        goto out;
    }
    for (int k = 0; k < n; k++)
        key[k] = (EigKey){wr[k], wi[k], k};
    order_eigenvalues(n, key);
    *all_real = 1;
    for (int k = 0; k < n; k++) {
        re[k] = key[k].re + 0.0;
        im[k] = key[k].im + 0.0;
        if (im[k] != 0)
            *all_real = 0;
    }
    if (V && !*all_real)
        rc = MGNUM_COMPLEX_VECTORS;
    else if (V)
        for (int c = 0; c < n; c++)
            put_vector(n, w, key[c].k, V, c);
out:
    free(a);
    free(key);
    return rc;
}

/* {==== LU: inverse and determinant ==== */
int mgnum_inverse(int n, const double *A, double *inv, double *rcond)
{
    if (rcond)
        *rcond = 0;
    if (!finite_matrix(n, A))
        return MGNUM_NOT_FINITE;
    size_t nn = (size_t)n * (size_t)n;
    double *a = malloc(sizeof(double) * (nn + 2 * (size_t)n));
    lapack_int *piv = malloc(sizeof *piv * (size_t)n);
    if (a == NULL || piv == NULL) {
        free(a);
        free(piv);
        return MGNUM_NO_MEMORY;
    }
    double *r = a + nn, *c = r + n, rowcnd, colcnd, amax, anorm, rc = 0;
    int status = MGNUM_SINGULAR;
    /* info > 0: row info (or column info - n) is zero */
    if (LAPACKE_dgeequb(LAPACK_ROW_MAJOR, n, n, A, n, r, c, &rowcnd, &colcnd, &amax) != 0)
        goto out;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            a[i * n + j] = r[i] * A[i * n + j] * c[j];           /* powers of 2: exact */
    anorm = LAPACKE_dlange(LAPACK_ROW_MAJOR, '1', n, n, a, n);
    lapack_int info = LAPACKE_dgetrf(LAPACK_ROW_MAJOR, n, n, a, n, piv);
    if (info < 0) {
        status = MGNUM_NO_MEMORY;
        goto out;
    }
    if (info > 0)                                               /* an exactly zero pivot */
        goto out;
    if (LAPACKE_dgecon(LAPACK_ROW_MAJOR, '1', n, a, n, anorm, &rc) != 0 || !(rc >= MGNUM_SINGULAR_RCOND))
        goto out;
    if (LAPACKE_dgetri(LAPACK_ROW_MAJOR, n, a, n, piv) != 0)
        goto out;
    /* (R A C)^-1 = C^-1 A^-1 R^-1, so A^-1 = C (R A C)^-1 R */
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            inv[i * n + j] = c[i] * a[i * n + j] * r[j];
    status = MGNUM_OK;
out:
    if (rcond)
        *rcond = rc;
    free(a);
    free(piv);
    return status;
}

int mgnum_det(int n, const double *A, double *det)
{
    if (!finite_matrix(n, A))
        return MGNUM_NOT_FINITE;
    size_t nn = (size_t)n * (size_t)n;
    double *a = malloc(sizeof(double) * nn);
    lapack_int *piv = malloc(sizeof *piv * (size_t)n);
    if (a == NULL || piv == NULL) {
        free(a);
        free(piv);
        return MGNUM_NO_MEMORY;
    }
    memcpy(a, A, sizeof(double) * nn);
    lapack_int info = LAPACKE_dgetrf(LAPACK_ROW_MAJOR, n, n, a, n, piv);
    int status = MGNUM_OK;
    if (info < 0) {
        status = MGNUM_NO_MEMORY;
    } else {
        double d = 1;
        for (int i = 0; i < n; i++)
            d *= piv[i] != i + 1 ? -a[i * n + i] : a[i * n + i];
        *det = d + 0.0;
    }
    free(a);
    free(piv);
    return status;
}
/* }==== */
