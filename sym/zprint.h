/* sym/zprint.h - large responses with named subexpressions (language.md 11.1
 * "Large responses"), as MotionGenesis's Zee prints them.
 *
 * A response is a ZpLine: fixed text and expressions (a scalar, or the
 * coefficients of a vector, dyadic or matrix, with the text between them).
 * zp_respond prints it through a callback as one transcript line when that
 * line has at most `limit` (20,000) characters, and otherwise first prints
 * lines `z1 = ...`, `z2 = ...` that name subexpressions, each at most `limit`
 * characters, each built from the script's names and earlier z's, and then
 * the response in terms of them.  A Zp is the context of one transcript: the
 * numbering of the z's and the nodes they name, which later large responses
 * reuse until a name a z is built from is defined again (zp_redefined).
 *
 * The lengths of texts are computed from the expression DAG without writing
 * the text (each node once, from its children's lengths), so the time and
 * memory are linear in the number of nodes, never in the written-out size. */
#ifndef MGC_ZPRINT_H
#define MGC_ZPRINT_H

#include "expr.h"

typedef struct Zp Zp;
typedef struct ZpLine ZpLine;

enum { ZP_LIMIT = 20000 };      /* the longest line of the transcript */

Zp  *zp_new(void);
void zp_free(Zp *z);
/* limit: the longest line; share: a subexpression at least this long that occurs twice
 * (in one response, or in an earlier large one) is named (tests use small values) */
void zp_set_limits(Zp *z, int limit, int share);
/* taken(name) says that the script has the name, so that no z is called so */
void zp_set_taken(Zp *z, int (*taken)(const char *name, void *ctx), void *ctx);
/* s was defined again: the z's built from it are no longer used */
void zp_redefined(Zp *z, Sym *s);
int  zp_count(const Zp *z);                 /* the z's named so far */
const char *zp_name_of(Zp *z, Ex *e);       /* e's z, or NULL */

/* a response's value: pieces in order (arena) */
ZpLine *zp_line(void);
void zp_text(ZpLine *l, const char *s);
void zp_value(ZpLine *l, Ex *e);            /* a whole value: ' + ' between its terms */
void zp_factor(ZpLine *l, Ex *e);           /* a coefficient before '*': a sum in parentheses */
char *zp_plain(ZpLine *l);                  /* the text without z's (arena) */
/* Does e's text begin with '-' (a negative number or product)?  Vectors print such a
 * coefficient as ' - ' and its negation. */
int  zp_negative(Ex *e);

/* Prints response `name` with value l, as lines emit(ctx, name, text): first the z's
 * it needs (name "z12"), then the response itself.  n: the number (n) the first line gets,
 * each line the next one; the line written is "-> (n) name = text". */
typedef void (*ZpEmit)(void *ctx, const char *name, const char *text);
void zp_respond(Zp *z, int n, const char *name, ZpLine *l, ZpEmit emit, void *ctx);

#endif
