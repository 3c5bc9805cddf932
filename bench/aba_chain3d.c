/* bench/aba_chain3d.c - the O(n) reference for the 3-D chain of bench/gen_chain.sh:
 * Featherstone's articulated-body algorithm (Rigid Body Dynamics Algorithms, table 7.1)
 * with full inertias, written by hand for this model.
 *
 * The model: n rigid bodies Bi; Bi rotates relative to B(i-1) (B0 = N) about Bix> (odd i)
 * or Biy> (even i) by qi, about its origin Bio, which is No for B1 and the point -L*B(i-1)z>
 * from B(i-1)o otherwise.  Bicm = Bio + a*Bix> - L/2*Biz>; mass mB; the inertia matrix
 * about Bicm in Bi is [Ixx Ixy Izx; Ixy Iyy Iyz; Izx Iyz Izz]; gravity is -g*Nz>.
 *
 * Spatial vectors are in body coordinates about the body's origin, motion (w, v) and force
 * (n, f).  Xup[i] takes motion vectors from B(i-1) to Bi: w_i = E w, v_i = E (v - r x w),
 * with E = Bi's axes in B(i-1) transposed and r = Bio from B(i-1)o in B(i-1); its transpose
 * takes forces back: f = E^T f_i, n = E^T n_i + r x f.  The joint axis is a unit vector of
 * the body, so U = IA S is a column of IA and D = S.U one of its diagonal entries.  Gravity
 * enters as the base's acceleration +g*Nz>.
 *
 *   y  = q1..qn, q1'..qn'   (2n states, the order of mgc's state vector)
 *   dy = their derivatives
 *
 * About 600 floating-point operations and one sin/cos per body (most of them the 6x6
 * transform of the articulated inertia to the parent). */
#include <math.h>

#include "aba_chain3d.h"

enum { MAXN = 4096 };

typedef struct { double c, s; int axis; } Joint;      /* axis 0: X, 1: Y */

/* u_child = E u_parent */
static void rot(const Joint *j, const double *u, double *o)
{
    if (j->axis == 0) {
        o[0] = u[0];
        o[1] = j->c * u[1] + j->s * u[2];
        o[2] = -j->s * u[1] + j->c * u[2];
    } else {
        o[0] = j->c * u[0] - j->s * u[2];
        o[1] = u[1];
        o[2] = j->s * u[0] + j->c * u[2];
    }
}

/* u_parent = E^T u_child */
static void rot_t(const Joint *j, const double *u, double *o)
{
    if (j->axis == 0) {
        o[0] = u[0];
        o[1] = j->c * u[1] - j->s * u[2];
        o[2] = j->s * u[1] + j->c * u[2];
    } else {
        o[0] = j->c * u[0] + j->s * u[2];
        o[1] = u[1];
        o[2] = -j->s * u[0] + j->c * u[2];
    }
}

static void cross(const double *a, const double *b, double *o)
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

/* motion vector of the parent -> the child (r = (0, 0, rz)) */
static void x_motion(const Joint *j, double rz, const double *m, double *o)
{
    double v[3] = {m[3] + rz * m[1], m[4] - rz * m[0], m[5]};     /* v - r x w */
    rot(j, m, o);
    rot(j, v, o + 3);
}

/* force vector of the child -> the parent */
static void xt_force(const Joint *j, double rz, const double *f, double *o)
{
    double n[3], fl[3];
    rot_t(j, f, n);
    rot_t(j, f + 3, fl);
    o[0] = n[0] - rz * fl[1];                                      /* n + r x f */
    o[1] = n[1] + rz * fl[0];
    o[2] = n[2];
    o[3] = fl[0];
    o[4] = fl[1];
    o[5] = fl[2];
}

int aba_chain3d(int n, const Chain3dParams *p, const double *y, double *dy)
{
    if (n < 1 || n >= MAXN)
        return -1;
    static double IA[MAXN][6][6], pA[MAXN][6], c[MAXN][6], a[MAXN][6], d[MAXN], u[MAXN];
    static Joint J[MAXN];
    const double *q = y, *qd = y + n;
    const double m = p->mB, L = p->L;

    /* the body's spatial inertia about its origin: [Ic - m C C, m C; -m C, m] */
    const double cx = p->a, cy = 0, cz = -L / 2;
    double I0[6][6] = {{0}};
    {
        double Ic[3][3] = {{p->Ixx, p->Ixy, p->Izx}, {p->Ixy, p->Iyy, p->Iyz}, {p->Izx, p->Iyz, p->Izz}};
        double cc[3] = {cx, cy, cz}, c2 = cx * cx + cy * cy + cz * cz;
        double C[3][3] = {{0, -cz, cy}, {cz, 0, -cx}, {-cy, cx, 0}};
        for (int r = 0; r < 3; r++)
            for (int s = 0; s < 3; s++) {
                I0[r][s] = Ic[r][s] + m * ((r == s ? c2 : 0) - cc[r] * cc[s]);
                I0[r][s + 3] = m * C[r][s];
                I0[s + 3][r] = m * C[r][s];
                I0[r + 3][s + 3] = r == s ? m : 0;
            }
    }

    /* ---- pass 1, outward: joint transforms, velocities, bias terms ---- */
    double v[6] = {0}, vp[6];
    for (int i = 0; i < n; i++) {
        Joint *j = &J[i];
        j->axis = i % 2;                    /* B1 (i = 0) about X, B2 about Y, ... */
        j->c = cos(q[i]);
        j->s = sin(q[i]);
        double rz = i == 0 ? 0 : -L;
        x_motion(j, rz, v, vp);
        vp[j->axis] += qd[i];
        for (int k = 0; k < 6; k++)
            v[k] = vp[k];
        /* c = v x (S qd): (w x s, vo x s) qd, s the unit axis */
        double s[3] = {0, 0, 0};
        s[j->axis] = qd[i];
        cross(v, s, c[i]);
        cross(v + 3, s, c[i] + 3);
        /* pA = v x* (I v) */
        double h[6];
        for (int r = 0; r < 6; r++) {
            double t = 0;
            for (int k = 0; k < 6; k++)
                t += I0[r][k] * v[k];
            h[r] = t;
        }
        double t1[3], t2[3];
        cross(v, h, t1);
        cross(v + 3, h + 3, t2);
        pA[i][0] = t1[0] + t2[0];
        pA[i][1] = t1[1] + t2[1];
        pA[i][2] = t1[2] + t2[2];
        cross(v, h + 3, pA[i] + 3);
        for (int r = 0; r < 6; r++)
            for (int k = 0; k < 6; k++)
                IA[i][r][k] = I0[r][k];
    }

    /* ---- pass 2, inward: articulated inertias and bias forces ---- */
    for (int i = n - 1; i >= 0; i--) {
        int k = J[i].axis;
        double U[6];
        for (int r = 0; r < 6; r++)
            U[r] = IA[i][r][k];
        d[i] = U[k];
        u[i] = -pA[i][k];
        if (i == 0)
            break;
        double Dinv = 1 / d[i], Ia[6][6], pa[6];
        for (int r = 0; r < 6; r++)
            for (int s = 0; s < 6; s++)
                Ia[r][s] = IA[i][r][s] - U[r] * U[s] * Dinv;
        for (int r = 0; r < 6; r++) {
            double t = pA[i][r] + U[r] * u[i] * Dinv;
            for (int s = 0; s < 6; s++)
                t += Ia[r][s] * c[i][s];
            pa[r] = t;
        }
        /* parent += X^T Ia X, X^T pa: P = X^T Ia column by column, then X^T P^T */
        double rz = -L, P[6][6], col[6], out[6];
        for (int s = 0; s < 6; s++) {
            for (int r = 0; r < 6; r++)
                col[r] = Ia[r][s];
            xt_force(&J[i], rz, col, out);
            for (int r = 0; r < 6; r++)
                P[r][s] = out[r];
        }
        for (int r = 0; r < 6; r++) {
            xt_force(&J[i], rz, P[r], out);       /* row r of P = column r of P^T */
            for (int s = 0; s < 6; s++)
                IA[i - 1][s][r] += out[s];
        }
        xt_force(&J[i], rz, pa, out);
        for (int r = 0; r < 6; r++)
            pA[i - 1][r] += out[r];
    }

    /* ---- pass 3, outward: accelerations ---- */
    double a0[6] = {0, 0, 0, 0, 0, p->g};        /* the base accelerates against gravity */
    const double *ap = a0;
    for (int i = 0; i < n; i++) {
        int k = J[i].axis;
        x_motion(&J[i], i == 0 ? 0 : -L, ap, a[i]);
        double t = u[i];
        for (int r = 0; r < 6; r++) {
            a[i][r] += c[i][r];
            t -= IA[i][r][k] * a[i][r];
        }
        double qdd = t / d[i];
        a[i][k] += qdd;
        dy[n + i] = qdd;
        dy[i] = qd[i];
        ap = a[i];
    }
    return 0;
}
