/* mech/rot.c - simple rotations and body/space-fixed sequences (language.md 3). */
#include "mech.h"

#include <string.h>

/* the elementary matrix C1, C2 or C3 of language.md 3.1 */
static void elementary(int axis, Ex *q, Ex *C[3][3])
{
    Ex *c = ex_fn1(FN_COS, q), *s = ex_fn1(FN_SIN, q);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            C[i][j] = ex_zero;
    int a = (axis + 1) % 3, b = (axis + 2) % 3;
    C[axis][axis] = ex_one;
    C[a][a] = c;
    C[b][b] = c;
    C[a][b] = s;
    C[b][a] = ex_neg(s);
}


static Ex *rate(Ex *q)
{
    Ex *d = ex_dt(q);
    return mech->apply ? mech->apply(d, mech->apply_ctx) : d;
}

int simple_rotation(Frame *b, Frame *a, int axis, Ex *q, int line)
{
    Ex *R[3][3];
    elementary(axis, q, R);
    Vec *w = vec_scale(vec_unit(b, axis), rate(q));
    frame_orient(b, a, R, w);
    b->orient_line = line;
    return 1;
}

int sequence_rotation(Frame *b, Frame *a, int body, const int axes[3], int n, Ex **q, int with_w, int line)
{
    int ax[3];
    Ex *ang[3];
    if (n < 1 || n > 3)
        return mech_fail("a rotation sequence has one to three axes");
    /* a space-fixed sequence i, j, k is the body-fixed sequence k, j, i with the angles reversed */
    for (int i = 0; i < n; i++) {
        ax[i] = body ? axes[i] : axes[n - 1 - i];
        ang[i] = body ? q[i] : q[n - 1 - i];
    }
    Ex *C[3][3][3] = {{{0}}};
    for (int i = 0; i < n; i++)
        elementary(ax[i], ang[i], C[i]);
    Ex *R[3][3];
    memcpy(R, C[0], sizeof R);
    for (int i = 1; i < n; i++)
        mat3_mul(C[i], R, R);
    Vec *w = NULL;
    if (with_w) {
        /* w = sum of ang_i' * (axis ax[i] of the frame after rotation i), expressed in b:
         * that axis, seen from b, is row ax[i] of (C[n-1] ... C[i+1])^T, i.e. b_Fi[.][ax[i]] */
        w = vec_zero();
        for (int i = 0; i < n; i++) {
            Ex *M[3][3];
            for (int r = 0; r < 3; r++)
                for (int c = 0; c < 3; c++)
                    M[r][c] = r == c ? ex_one : ex_zero;
            for (int k = i + 1; k < n; k++)
                mat3_mul(C[k], M, M);
            for (int r = 0; r < 3; r++)
                if (!ex_is_zero(M[r][ax[i]]))
                    w = vec_add(w, vec_scale(vec_unit(b, r), ex_mul(M[r][ax[i]], rate(ang[i]))));
        }
    }
    frame_orient(b, a, R, w);
    b->orient_line = line;
    return 1;
}
