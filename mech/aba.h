/* mech/aba.h - the recursive (O(n)) form of Kane's (and Lagrange's) equations for a tree of bodies: the
 * articulated-body algorithm as a straight-line program of scalar steps (issue 18).
 *
 * Every quantity is a number in N's basis that the program computes once, in order: each
 * frame's direction cosines to N, angular velocity and angular acceleration with the
 * accelerations of the speeds zero (its "bias"), each point's position and bias
 * acceleration, then per body its joint's motion subspace (the partial angular velocities
 * and velocities in the joint's own speeds), the bias of its acceleration relative to its
 * parent, its inertia in N, the applied forces and torques as one force at its mass centre
 * and a moment, and the three passes of the algorithm (Featherstone's, with each body's
 * motion referred to its mass centre: A_i = X_i A_p + S_i u_i' + c_i).  Only what changes
 * with the state is a step; each step's expression is small (it names the earlier steps),
 * so the program grows as the number of bodies.
 *
 * The system must be a tree of joints: every generalized speed moves one body's joint and
 * the bodies below it, and a body moves relative to its parent through its own joint's
 * speeds only (checked at two random states).  Otherwise mech_recursive declines with the
 * reason in mech->err, and the dense equations are the way. */
#ifndef MGC_ABA_H
#define MGC_ABA_H

#include "mech.h"

typedef struct RecStep {
    Sym *sym;               /* the local it is stored in */
    Ex *def;                /* in constants, states, t and earlier steps */
    const char *note;       /* a comment before it (a body's first step), or NULL */
    int pivot;              /* a pivot of a joint's inertia: must be > 0 (else singular) */
    int seg;                /* its segment: the steps of one body in one pass (consecutive) */
    const char *segname;    /* that body's name */
} RecStep;

typedef struct RecProg {
    int n;
    RecStep *s;
    int nu;
    Sym **u;                /* the generalized speeds */
    Ex **acc;               /* acc[r]: the value of u[r]' (an expression of the steps) */
    int nbody, njoint;      /* bodies of the tree; bodies with a joint of their own */
} RecProg;

/* The program for the nu generalized speeds u (arena).  tau, if not NULL: a generalized
 * force for each speed besides those of the applied forces and torques (Lagrange's
 * -D(U, qj) with uj = qj'), in the same sense as they.  0: declined (mech->err says why). */
int mech_recursive(int nu, Sym **u, Ex **tau, RecProg **out);

#endif
