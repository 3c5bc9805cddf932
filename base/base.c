/* base/base.c - arena, xmalloc, growable arrays, names.  See base.h. */
#include "base.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void mg_unreachable(const char *file, int line)
{
    fprintf(stderr, "mgc: internal error at %s:%d\n", file, line);
    abort();
}

void *xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p) {
        fputs("mgc: out of memory\n", stderr);
        abort();
    }
    return p;
}

void *xcalloc(size_t n, size_t size)
{
    void *p = calloc(n ? n : 1, size ? size : 1);
    if (!p) {
        fputs("mgc: out of memory\n", stderr);
        abort();
    }
    return p;
}

void *xrealloc(void *p, size_t n)
{
    p = realloc(p, n ? n : 1);
    if (!p) {
        fputs("mgc: out of memory\n", stderr);
        abort();
    }
    return p;
}

/* The arena is a list of blocks; big requests get a block of their own. */
typedef struct Block { struct Block *next; size_t used, size; max_align_t data[]; } Block;
static Block *blocks;
static PtrVec tracked;
enum { BLOCK_SIZE = 1 << 20 };

void *arena_alloc(size_t n)
{
    n = (n + sizeof(max_align_t) - 1) / sizeof(max_align_t) * sizeof(max_align_t);
    if (!blocks || blocks->used + n > blocks->size) {
        size_t size = n > BLOCK_SIZE / 4 ? n : BLOCK_SIZE;
        Block *b = xmalloc(sizeof(Block) + size);
        b->used = 0;
        b->size = size;
        if (blocks && size == n) {          /* keep the current block for small requests */
            b->next = blocks->next;
            blocks->next = b;
            b->used = n;
            memset(b->data, 0, n);
            return b->data;
        }
        b->next = blocks;
        blocks = b;
    }
    void *p = (char *)blocks->data + blocks->used;
    blocks->used += n;
    memset(p, 0, n);
    return p;
}

char *arena_strndup(const char *s, size_t n)
{
    char *p = arena_alloc(n + 1);
    memcpy(p, s, n);
    p[n] = 0;
    return p;
}

char *arena_strdup(const char *s) { return arena_strndup(s, strlen(s)); }

char *arena_printf(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    char *p = arena_alloc((size_t)n + 1);
    va_start(ap, fmt);
    vsnprintf(p, (size_t)n + 1, fmt, ap);
    va_end(ap);
    return p;
}

void *arena_track(void *p)
{
    /* tracked pointers are stored in a plain malloc'ed array (not tracked itself) */
    if (tracked.n == tracked.cap) {
        tracked.cap = tracked.cap ? 2 * tracked.cap : 64;
        tracked.v = xrealloc(tracked.v, (size_t)tracked.cap * sizeof *tracked.v);
    }
    tracked.v[tracked.n++] = p;
    return p;
}

void arena_free_all(void)
{
    while (blocks) {
        Block *next = blocks->next;
        free(blocks);
        blocks = next;
    }
    for (int i = 0; i < tracked.n; i++)
        free(tracked.v[i]);
    free(tracked.v);
    tracked.v = NULL;
    tracked.n = tracked.cap = 0;
}

void vec_push(PtrVec *a, void *p)
{
    if (a->n == a->cap) {
        int cap = a->cap ? 2 * a->cap : 8;
        void **v = arena_alloc((size_t)cap * sizeof *v);
        if (a->n)
            memcpy(v, a->v, (size_t)a->n * sizeof *v);
        a->v = v;
        a->cap = cap;
    }
    a->v[a->n++] = p;
}

int name_eq(const char *a, const char *b)
{
    for (; *a && *b; a++, b++)
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b))
            return 0;
    return *a == *b;
}

uint64_t hash_bytes(const void *p, size_t n, uint64_t h)
{
    const unsigned char *s = p;
    if (!h)
        h = 1469598103934665603ull;
    for (size_t i = 0; i < n; i++) {
        h ^= s[i];
        h *= 1099511628211ull;
    }
    return h;
}

uint64_t hash_name(const char *s)
{
    uint64_t h = 1469598103934665603ull;
    for (; *s; s++) {
        h ^= (unsigned char)tolower((unsigned char)*s);
        h *= 1099511628211ull;
    }
    return h;
}

int idset_add(IdSet *v, int id)
{
    if (2 * (v->n + 1) > v->cap) {
        IdSet g = {NULL, v->cap ? 2 * v->cap : 64, 0};
        g.ids = xcalloc(g.cap, sizeof *g.ids);
        for (size_t i = 0; i < v->cap; i++)
            if (v->ids[i])
                idset_add(&g, v->ids[i]);
        free(v->ids);
        *v = g;
    }
    size_t j = ((size_t)id * 2654435761u) & (v->cap - 1);
    while (v->ids[j]) {
        if (v->ids[j] == id)
            return 0;
        j = (j + 1) & (v->cap - 1);
    }
    v->ids[j] = id;
    v->n++;
    return 1;
}

int idset_has(const IdSet *v, int id)
{
    if (!v->cap)
        return 0;
    for (size_t j = ((size_t)id * 2654435761u) & (v->cap - 1); v->ids[j]; j = (j + 1) & (v->cap - 1))
        if (v->ids[j] == id)
            return 1;
    return 0;
}

void idset_free(IdSet *v)
{
    free(v->ids);
    v->ids = NULL;
    v->cap = v->n = 0;
}
