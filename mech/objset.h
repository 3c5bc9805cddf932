/* mech/objset.h - what the methods of mech/ (kane.c, lagrange.c) take of objset.c: one
 * object's mass, mass centre, inertia and Euler terms.  For mech/'s own files: eval/ reads
 * mech.h only. */
#ifndef MGC_OBJSET_H
#define MGC_OBJSET_H

#include "mech.h"

/* its mass, with the current definitions; 0: none (reported once, mech_fail_on) */
int obj_mass(MObj *o, Ex **m);
/* its mass centre: the particle, or the body's cm */
Point *obj_point(MObj *o);
/* a body's inertia about its mass centre (zero when the script gave none) */
int obj_inertia(MObj *o, Dyad **I);
/* I.alf + w x I.w of body b in N */
int obj_euler(Frame *b, Vec **out);

#endif
