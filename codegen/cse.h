/* codegen/cse.h - common-subexpression elimination for generated code: the
 * nodes that several expressions of one function share (or that one of them
 * prints twice, as b*b) are computed once, as locals in dependency order, and
 * the expressions are printed in terms of them.  Cse plans the locals and prints
 * expressions in the target's language; the target writes each local (C:
 * `const double mg_zN = ...;`) through a callback.
 *
 * Use: cse_use() every expression the function will print; then, in the
 * order they are printed, cse_def() for each named
 * local (an assigned name) and cse_expr() for each other expression.  Both
 * have the locals the expression needs written first and return its text.  Output
 * depends only on the expressions and the order of the calls (node ids and
 * first use, never addresses), so it is reproducible. */
#ifndef MGC_CSE_H
#define MGC_CSE_H

#include <stdio.h>

#include "expr.h"

typedef struct Cse Cse;

/* a sum or product of more operands than this is computed in parts of this many (cse.c) */
enum { CSE_CHUNK = 200 };

/* Write the local number k (0, 1, ...) whose value is text, to f after indent;
 * return the identifier that stands for it from now on. */
typedef const char *(*CseLocalFn)(void *lctx, FILE *f, const char *indent, int k, const char *text);

Cse *cse_new(const ExLang *lang, SymCNameFn sym_name, void *ctx, CseLocalFn local, void *lctx);
void cse_use(Cse *c, Ex *e);
/* e's text, after writing (indented) the locals it needs that are not written yet */
const char *cse_expr(Cse *c, FILE *f, const char *indent, Ex *e);
/* the same for the definition of the local `id`, which stands for e afterwards */
const char *cse_def(Cse *c, FILE *f, const char *indent, Ex *e, const char *id);
int  cse_nlocals(const Cse *c);             /* locals written so far */
/* After each local written, next(ctx, cur) may return another stream to continue in (the
 * next part of a function split in several); cse_stream() is the one in use. */
typedef FILE *(*CseNextFn)(void *ctx, FILE *cur);
void cse_set_next(Cse *c, CseNextFn next, void *ctx);
FILE *cse_stream(Cse *c, FILE *f);
/* ask next() now (after the caller wrote to the stream itself); returns the stream in use */
FILE *cse_next(Cse *c, FILE *f);
/* A part of a long sum or product (cse.c) whose value is text, which reads the n
 * identifiers ids (symbols and locals, in the order printed): part() may return the text
 * that computes it instead (C: a call of a function of its own, which gcc compiles much
 * faster than one long function), or NULL to keep text. */
typedef const char *(*CsePartFn)(void *ctx, const char *text, int n, const char *const *ids);
void cse_set_part(Cse *c, CsePartFn part, void *ctx);
void cse_free(Cse *c);

#endif
