/* mech/kane.h - what lagrange.c takes of kane.c: the generalized active forces.  For mech/'s
 * own files: eval/ reads mech.h (kane_dynamics, appell_dynamics) only. */
#ifndef MGC_KANE_H
#define MGC_KANE_H

#include "mech.h"

/* the terms of F_r, the generalized active force of speed u[r] (r < nu), pushed onto F[r]:
 * every applied force and torque, action and reaction; 0: a velocity is not known */
int kane_active(int nu, Sym **u, PtrVec *F);

#endif
