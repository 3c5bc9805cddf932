/* mech/tree.h - the particles and bodies of a system as one tree of bodies, the seam
 * between mech/ and a recursive (O(n)) form of the equations of motion (issue 18).
 *
 * Every particle and rigid body is a body of the tree.  The speeds a body moves with are
 * the generalized speeds its angular velocity and its mass centre's velocity in N depend
 * on; its parent is the body that moves with all of them but its own joint's, and the
 * joint's speeds are the rest.  A particle has no frame of its own: it turns with its
 * parent (N at the root), so its joint is a translation, whatever frames its position was
 * written in (the pendulum's links rotated from N while its points form a chain).  The
 * builder declines -- 0, with the reason in mech->err -- when a speed belongs to two
 * joints, when a body's speeds are not those of one parent plus its own, or when its
 * motion relative to its parent (angular velocity, and velocity of its mass centre less
 * the parent's rigid motion) depends on speeds other than its joint's. */
#ifndef MGC_TREE_H
#define MGC_TREE_H

#include "mech.h"

typedef struct TreeBody {
    int parent;             /* index in Tree.b (always before this one), -1: N */
    Point *p;               /* the particle, or NULL */
    Frame *b;               /* the rigid body, or NULL */
    Point *cm;              /* the mass centre (the particle itself) */
    Ex *mass;
    Dyad *inertia;          /* about cm; NULL for a particle */
    Frame *frame;           /* the frame it turns with: its own, or its parent's (N at the root) */
    Vec *w, *v;             /* w_frame_N> and v_cm_N> */
    int nj, *js;            /* the joint's speeds, indices into the speeds given */
    Vec **pw, **pv;         /* the partials of w and v in those speeds */
} TreeBody;

typedef struct Tree { int n; TreeBody *b; } Tree;

/* the tree of the system's bodies for the nu generalized speeds u (arena) */
int mech_tree(int nu, Sym **u, Tree **out);

#endif
