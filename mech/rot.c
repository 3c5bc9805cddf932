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

/* B_A from the Euler parameters e0..e3 (e0 the scalar part), as language.md 3.2 writes A_B, used
 * as written (not normalized); no angular velocity */
int euler_rotation(Frame *b, Frame *a, Ex *e[4], int line)
{
    Ex *two = ex_int(2), *sq[4], *AB[3][3], *R[3][3];
    for (int i = 0; i < 4; i++)
        sq[i] = ex_pow(e[i], two);
    Ex *e0 = e[0], *e1 = e[1], *e2 = e[2], *e3 = e[3];
    AB[0][0] = ex_sub(ex_sub(ex_add(sq[0], sq[1]), sq[2]), sq[3]);
    AB[0][1] = ex_mul(two, ex_sub(ex_mul(e1, e2), ex_mul(e0, e3)));
    AB[0][2] = ex_mul(two, ex_add(ex_mul(e1, e3), ex_mul(e0, e2)));
    AB[1][0] = ex_mul(two, ex_add(ex_mul(e1, e2), ex_mul(e0, e3)));
    AB[1][1] = ex_sub(ex_add(ex_sub(sq[0], sq[1]), sq[2]), sq[3]);
    AB[1][2] = ex_mul(two, ex_sub(ex_mul(e2, e3), ex_mul(e0, e1)));
    AB[2][0] = ex_mul(two, ex_sub(ex_mul(e1, e3), ex_mul(e0, e2)));
    AB[2][1] = ex_mul(two, ex_add(ex_mul(e2, e3), ex_mul(e0, e1)));
    AB[2][2] = ex_add(ex_sub(ex_sub(sq[0], sq[1]), sq[2]), sq[3]);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            R[i][j] = AB[j][i];
    frame_orient(b, a, R, NULL);
    b->orient_line = line;
    return 1;
}

/* the rates e0'..e3' from the measures wx, wy, wz of w_B_A> along Bx>, By>, Bz> (3.2) */
void euler_rates(Ex *e[4], Ex *w[3], Ex *rate_out[4])
{
    Ex *half = ex_rat(1, 2);
    Ex *e0 = e[0], *e1 = e[1], *e2 = e[2], *e3 = e[3], *wx = w[0], *wy = w[1], *wz = w[2];
    rate_out[0] = ex_mul(ex_neg(half), ex_add(ex_add(ex_mul(e1, wx), ex_mul(e2, wy)), ex_mul(e3, wz)));
    rate_out[1] = ex_mul(half, ex_add(ex_sub(ex_mul(e0, wx), ex_mul(e3, wy)), ex_mul(e2, wz)));
    rate_out[2] = ex_mul(half, ex_sub(ex_add(ex_mul(e3, wx), ex_mul(e0, wy)), ex_mul(e1, wz)));
    rate_out[3] = ex_mul(half, ex_add(ex_add(ex_neg(ex_mul(e2, wx)), ex_mul(e1, wy)), ex_mul(e0, wz)));
}

/* a simple rotation by q about the unit vector with measures u[0..2] in A's basis (3.2):
 * A_B = cos(q)*1 + (1 - cos(q))*u u^T + sin(q)*S(u); with_w: w_B_A> = q'*u> (in A's basis) */
int axis_rotation(Frame *b, Frame *a, Ex *u[3], Ex *q, int with_w, int line)
{
    Ex *c = ex_fn1(FN_COS, q), *s = ex_fn1(FN_SIN, q), *omc = ex_sub(ex_one, c), *R[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            /* S(u)[i][j] = -eps_ijk u_k: [0, -u3, u2; u3, 0, -u1; -u2, u1, 0] */
            Ex *S = ex_zero;
            if (i != j) {
                int k = 3 - i - j;
                S = (j == (i + 1) % 3) ? ex_neg(u[k]) : u[k];
            }
            Ex *ab = ex_add(ex_mul(omc, ex_mul(u[i], u[j])), ex_mul(s, S));
            if (i == j)
                ab = ex_add(c, ab);
            R[j][i] = ab;               /* B_A is the transpose of A_B */
        }
    Vec *w = NULL;
    if (with_w) {
        w = vec_zero();
        for (int i = 0; i < 3; i++)
            w = vec_add(w, vec_scale(vec_unit(a, i), ex_mul(u[i], rate(q))));
    }
    frame_orient(b, a, R, w);
    b->orient_line = line;
    return 1;
}
