/* base/base.c - arena, xmalloc, growable arrays, names.  See base.h. */
#include "base.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

void mg_unreachable(const char *file, int line)
{
    fprintf(stderr, "mgc: internal error at %s:%d\n", file, line);
    abort();
}

/* ---- the memory budget (language.md 0.12, "Memory") ----
 * Every allocation of mgc's own goes through xmalloc, xcalloc or xrealloc (the arena's blocks
 * too), which charge what they ask for.  Once STEP bytes have been asked for since the last
 * look (or at once for a request of STEP or more), the resident size of the process is read
 * from /proc/self/statm: a request that would take it past the budget less one STEP (what
 * may be asked for before the next look) goes to the handler instead of malloc.  The
 * resident size is what the kernel's out-of-memory killer counts, and it covers what is
 * allocated without xmalloc (stdio, LAPACK's work arrays, the stack). */
static size_t budget;               /* bytes; 0: none (mem_budget_init not called), or passed */
static size_t budget_given;         /* what mem_budget_init set */
static size_t step, since, charged;
static int statm = -2;              /* the open /proc/self/statm, -1: not readable */
static MemExceedFn exceed_fn;

static size_t resident(void)
{
    if (statm == -2)
        statm = open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
    char buf[128];
    ssize_t n = statm >= 0 ? pread(statm, buf, sizeof buf - 1, 0) : -1;
    if (n <= 0)
        return charged;             /* no /proc: what mgc asked for */
    buf[n] = 0;
    unsigned long long size = 0, res = 0;
    if (sscanf(buf, "%llu %llu", &size, &res) != 2)
        return charged;
    return (size_t)res * (size_t)sysconf(_SC_PAGESIZE);
}

static MG_NORETURN void exceeded(size_t need, int system)
{
    MemExceedFn fn = exceed_fn;
    budget = 0;                     /* the handler's own allocations are not charged */
    exceed_fn = NULL;
    if (fn)
        fn(need, system);
    fputs("mgc: out of memory\n", stderr);
    abort();
}

static void charge(size_t n)
{
    if (!budget)
        return;
    charged += n;
    since += n;
    if (since < step && n < step)
        return;
    since = 0;
    size_t rss = resident();
    if (rss + n > budget - step || rss + n < rss)
        exceeded(rss + n, 0);
}

static void *got(void *p, size_t n)
{
    if (!p) {
        if (budget || exceed_fn)
            exceeded(resident() + n, 1);
        fputs("mgc: out of memory\n", stderr);
        abort();
    }
    return p;
}

/* the budget: the machine's physical memory (or the control group's limit, when lower), of
 * which three quarters; under an address-space limit (ulimit -v), half of that limit */
static size_t default_budget(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), psize = sysconf(_SC_PAGESIZE);
    unsigned long long phys = pages > 0 && psize > 0 ? (unsigned long long)pages * (unsigned long long)psize : 0;
    FILE *f = fopen("/sys/fs/cgroup/memory.max", "r");
    if (f) {
        unsigned long long cg;
        if (fscanf(f, "%llu", &cg) == 1 && cg > 0 && (phys == 0 || cg < phys))
            phys = cg;
        fclose(f);
    }
    unsigned long long b = phys ? phys / 4 * 3 : (unsigned long long)SIZE_MAX;
    struct rlimit rl;
    if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY && rl.rlim_cur / 2 < b)
        b = rl.rlim_cur / 2;
    return b > SIZE_MAX ? SIZE_MAX : (size_t)b;
}

int mem_budget_init(const char *limit_mb, MemExceedFn fn)
{
    size_t b;
    if (limit_mb && *limit_mb) {
        char *end;
        errno = 0;
        double mb = strtod(limit_mb, &end);
        while (isspace((unsigned char)*end))
            end++;
        if (errno || *end || end == limit_mb || !(mb >= 1) || mb > (double)SIZE_MAX / 1048576.0 / 2)
            return 0;
        b = (size_t)(mb * 1048576.0);
    } else {
        b = default_budget();
    }
    step = b / 64;
    if (step > (16u << 20))
        step = 16u << 20;
    if (step < (64u << 10))
        step = 64u << 10;
    budget = budget_given = b;
    exceed_fn = fn;
    since = step;                   /* look at the first request */
    return 1;
}

size_t mem_budget(void) { return budget_given; }

void *xmalloc(size_t n)
{
    charge(n);
    return got(malloc(n ? n : 1), n);
}

void *xcalloc(size_t n, size_t size)
{
    size_t total = n * size;
    if (size && total / size != n)
        total = SIZE_MAX;
    charge(total);
    return got(calloc(n ? n : 1, size ? size : 1), total);
}

void *xrealloc(void *p, size_t n)
{
    charge(n);
    return got(realloc(p, n ? n : 1), n);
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
