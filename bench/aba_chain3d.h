/* bench/aba_chain3d.h - the O(n) articulated-body reference of the 3-D chain */
#ifndef ABA_CHAIN3D_H
#define ABA_CHAIN3D_H

/* the constants of bench/gen_chain.sh chain3d: mass, link length, offset of the mass
 * centre along Bix>, gravity, and the inertia matrix about Bicm in Bi (moments, products
 * as MotionGenesis's SetMassInertia takes them: the matrix entries) */
typedef struct Chain3dParams { double mB, L, a, g, Ixx, Iyy, Izz, Ixy, Iyz, Izx; } Chain3dParams;

/* y = q1..qn, q1'..qn'; dy their derivatives.  0, or -1 for a bad n. */
int aba_chain3d(int n, const Chain3dParams *p, const double *y, double *dy);

#endif
