/* bench/aba_pendcart.h - the O(n) articulated-body reference of the pendulum on a cart */
#ifndef ABA_PENDCART_H
#define ABA_PENDCART_H

/* mi, Li: a mass and a length per link (n of each; bench/gen_chain.sh pendcartd), or NULL
 * for the shared m and L */
typedef struct AbaParams { double mc, m, L, g; const double *mi, *Li; } AbaParams;

/* y = x, q1..qn, x', q1'..qn'; dy their derivatives. 0, or -1 for a bad n. */
int aba_pendcart(int n, const AbaParams *p, const double *y, double *dy);

#endif
