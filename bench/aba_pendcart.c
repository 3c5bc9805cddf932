/* bench/aba_pendcart.c - the O(n) reference for the planar n-link pendulum on a cart of
 * bench/gen_chain.sh: Featherstone's articulated-body algorithm in planar spatial algebra.
 *
 * The model: a cart C of mass mc slides on Nx> (coordinate x); link i (i = 1..n) is
 * massless, of length L, at the absolute angle qi about Nz>, and carries a point mass m at
 * its end P_i = P_(i-1) + L*(sin qi, -cos qi) (P_0 = (x, 0)); gravity is -g*Ny>.  With
 * p->mi and p->Li, link i has its own mass mi[i-1] and length Li[i-1] (pendcartd).
 *
 * Every quantity is expressed in the Newtonian frame about its origin No, so no
 * coordinate transforms are needed between bodies (the joint axes move instead):
 *   motion vector  v = (w, vx, vy)  (w = angular rate, (vx, vy) = velocity of the body
 *                                    point at No),
 *   force vector   f = (n, fx, fy)  (n = moment about No),
 *   a point mass m at c:  I = m*[cx^2+cy^2, -cy, cx; -cy, 1, 0; cx, 0, 1],
 *   prismatic joint along Nx>: S = (0, 1, 0);  revolute joint at p: S = (1, py, -px).
 * Body 0 is the cart (joint: x), body i the mass of link i (joint: qi - q(i-1), the angle
 * relative to its parent; the cart does not rotate, so q0 = 0). The three passes are the
 * textbook ones (Featherstone, Rigid Body Dynamics Algorithms, table 7.1) with all
 * transforms the identity; the relative joint accelerations are summed back to the
 * absolute q1''..qn''.
 *
 *   y  = x, q1..qn, x', q1'..qn'   (2n+2 states, the order of mgc's state vector)
 *   dy = their derivatives
 *
 * About 110 floating-point operations and 2 sin/cos per link. */
#include <math.h>
#include <stdlib.h>

#include "aba_pendcart.h"

/* symmetric 3x3 as 6 numbers: 00 01 02 11 12 22 */
typedef struct { double a00, a01, a02, a11, a12, a22; } Sym3;

enum { MAXN = 4096 };

int aba_pendcart(int n, const AbaParams *p, const double *y, double *dy)
{
    if (n < 1 || n >= MAXN)
        return -1;
    /* per body 0..n: joint axis S, velocity-product acceleration c, articulated inertia IA,
     * bias force pA, and U = IA*S, Dinv = 1/(S.U), u = -S.pA */
    static double S[MAXN][3], c[MAXN][3], pA[MAXN][3], U[MAXN][3], Dinv[MAXN], u[MAXN];
    static Sym3 IA[MAXN];
    const double *q = y + 1, *qd = y + n + 2;
    const double g = p->g;

    /* ---- pass 1, outward: positions, joint axes, velocities, bias terms ---- */
    double px = y[0], py = 0;                  /* the pivot of the next joint: P_(i-1) */
    double w = 0, vx = y[n + 1], vy = 0;       /* spatial velocity of body i */
    for (int i = 0; i <= n; i++) {
        double mass, cx, cy;
        if (i == 0) {
            S[0][0] = 0; S[0][1] = 1; S[0][2] = 0;
            c[0][0] = c[0][1] = c[0][2] = 0;    /* S0 is constant, v_base = 0 */
            mass = p->mc;
            cx = px; cy = py;
        } else {
            double th_d = qd[i - 1] - (i > 1 ? qd[i - 2] : 0);   /* relative joint rate */
            double s0 = 1, s1 = py, s2 = -px;
            S[i][0] = s0; S[i][1] = s1; S[i][2] = s2;
            /* v_i = v_(i-1) + S*th_d;  c_i = v_i x S*th_d (motion cross product) */
            w += th_d;
            vx += s1 * th_d;
            vy += s2 * th_d;
            c[i][0] = 0;
            c[i][1] = (-w * s2 + vy * s0) * th_d;
            c[i][2] = (w * s1 - vx * s0) * th_d;
            double sn = sin(q[i - 1]), cs = cos(q[i - 1]);
            double L = p->Li ? p->Li[i - 1] : p->L;
            px += L * sn;
            py -= L * cs;
            mass = p->mi ? p->mi[i - 1] : p->m;
            cx = px; cy = py;
        }
        /* rigid-body inertia of a point mass at (cx, cy), and its bias force
         * pA = v x* (I v) - f_gravity */
        Sym3 I = {mass * (cx * cx + cy * cy), -mass * cy, mass * cx, mass, 0, mass};
        IA[i] = I;
        double h1 = I.a01 * w + I.a11 * vx;
        double h2 = I.a02 * w + I.a22 * vy;
        /* (w, vx, vy) x* (h0, h1, h2) = (vx*h2 - vy*h1, -w*h2, w*h1) */
        pA[i][0] = vx * h2 - vy * h1 - (-mass * g * cx);
        pA[i][1] = -w * h2;
        pA[i][2] = w * h1 - (-mass * g);
    }

    /* ---- pass 2, inward: articulated inertias and bias forces ---- */
    for (int i = n; i >= 0; i--) {
        const Sym3 *A = &IA[i];
        double s0 = S[i][0], s1 = S[i][1], s2 = S[i][2];
        double U0 = A->a00 * s0 + A->a01 * s1 + A->a02 * s2;
        double U1 = A->a01 * s0 + A->a11 * s1 + A->a12 * s2;
        double U2 = A->a02 * s0 + A->a12 * s1 + A->a22 * s2;
        double Di = s0 * U0 + s1 * U1 + s2 * U2;
        double ui = -(s0 * pA[i][0] + s1 * pA[i][1] + s2 * pA[i][2]);
        double r = 1 / Di;
        U[i][0] = U0; U[i][1] = U1; U[i][2] = U2;
        Dinv[i] = r;
        u[i] = ui;
        if (i == 0)
            break;
        /* Ia = IA - U U^T / D;  pa = pA + Ia c + U u / D;  added to the parent */
        Sym3 Ia = {A->a00 - U0 * U0 * r, A->a01 - U0 * U1 * r, A->a02 - U0 * U2 * r,
                   A->a11 - U1 * U1 * r, A->a12 - U1 * U2 * r, A->a22 - U2 * U2 * r};
        double k = ui * r;
        double c1 = c[i][1], c2 = c[i][2];      /* c[i][0] = 0 */
        double pa0 = pA[i][0] + Ia.a01 * c1 + Ia.a02 * c2 + U0 * k;
        double pa1 = pA[i][1] + Ia.a11 * c1 + Ia.a12 * c2 + U1 * k;
        double pa2 = pA[i][2] + Ia.a12 * c1 + Ia.a22 * c2 + U2 * k;
        Sym3 *P = &IA[i - 1];
        P->a00 += Ia.a00; P->a01 += Ia.a01; P->a02 += Ia.a02;
        P->a11 += Ia.a11; P->a12 += Ia.a12; P->a22 += Ia.a22;
        pA[i - 1][0] += pa0; pA[i - 1][1] += pa1; pA[i - 1][2] += pa2;
    }

    /* ---- pass 3, outward: accelerations ---- */
    double a0 = 0, a1 = 0, a2 = 0;              /* the base does not move */
    for (int i = 0; i <= n; i++) {
        a1 += c[i][1];
        a2 += c[i][2];
        double thdd = (u[i] - (U[i][0] * a0 + U[i][1] * a1 + U[i][2] * a2)) * Dinv[i];
        a0 += S[i][0] * thdd;
        a1 += S[i][1] * thdd;
        a2 += S[i][2] * thdd;
        if (i == 0)
            dy[n + 1] = thdd;                  /* x'' */
        else
            dy[n + 1 + i] = a0;                /* the absolute angular acceleration qi'' */
    }
    for (int i = 0; i <= n; i++)
        dy[i] = y[n + 1 + i];
    return 0;
}
