/* base/base.h - what every stage of mgc shares: the arena, growable arrays,
 * case-insensitive names, and the out-of-memory policy.
 *
 * Memory policy: one arena per compilation.  Every AST node, expression node,
 * symbol, frame and string is allocated from the arena with arena_alloc() and
 * never freed one by one; the whole arena goes at exit (arena_free_all).  Hash
 * tables and growable arrays are malloc'ed and owned by the arena too
 * (arena_track), so they go with it.
 *
 * The memory budget (language.md 0.12): after mem_budget_init, xmalloc, xcalloc and xrealloc
 * (hence the arena) never take the process's resident size past the budget; a request that
 * would, or one that malloc refuses, calls the handler with the size the process would need
 * (system: 1 when malloc refused), which reports it and exits.  Without mem_budget_init (the
 * unit tests), running out of memory prints a message and aborts.
 */
#ifndef MGC_BASE_H
#define MGC_BASE_H

#include <stddef.h>
#include <stdint.h>

#if defined(__GNUC__)
#define MG_PRINTF(a, b) __attribute__((format(printf, a, b)))
#define MG_NORETURN _Noreturn
#else
#define MG_PRINTF(a, b)
#define MG_NORETURN _Noreturn
#endif

#define unreachable() mg_unreachable(__FILE__, __LINE__)
MG_NORETURN void mg_unreachable(const char *file, int line);

/* limit_mb: MGC_MEMORY_LIMIT, a number of MB (NULL or "": three quarters of the physical
 * memory, or half of an address-space limit when lower); returns 0 when it is not a number
 * of 1 or more */
typedef void (*MemExceedFn)(size_t need, int system);
int    mem_budget_init(const char *limit_mb, MemExceedFn fn);
size_t mem_budget(void);                /* bytes; 0: none */

void *xmalloc(size_t n);
void *xcalloc(size_t n, size_t size);
void *xrealloc(void *p, size_t n);

void *arena_alloc(size_t n);             /* zeroed, aligned for any type */
char *arena_strdup(const char *s);
char *arena_strndup(const char *s, size_t n);
char *arena_printf(const char *fmt, ...) MG_PRINTF(1, 2);
void *arena_track(void *malloced);       /* free() it with the arena */
void  arena_free_all(void);

/* Growable array of pointers (arena-tracked storage). */
typedef struct PtrVec { void **v; int n, cap; } PtrVec;
void vec_push(PtrVec *a, void *p);

/* A set of positive ids (expression nodes), to visit a DAG once: idset_add returns 1 when
 * the id is new.  malloc'ed; idset_free releases it. */
typedef struct IdSet { int *ids; size_t cap, n; } IdSet;
int  idset_add(IdSet *s, int id);
int  idset_has(const IdSet *s, int id);
void idset_free(IdSet *s);

int  name_eq(const char *a, const char *b);      /* case-insensitive equality */
uint64_t hash_bytes(const void *p, size_t n, uint64_t h);
uint64_t hash_name(const char *s);               /* case-insensitive */

#endif
