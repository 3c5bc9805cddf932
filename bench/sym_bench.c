/* bench/sym_bench.c - figures for the symbolic core (not a timed test): builds
 * large generated expressions, nested sums and products of about 1e4 and 1e5
 * nodes, differentiates them with respect to several variables (D) and in
 * time (Dt), and prints for each step the time, the nodes created, the size of
 * the result (distinct nodes) and the peak resident memory (getrusage).
 *
 *   tree   nested sums and products, each of 2 to 4 fresh subtrees, with
 *          random coefficients and exponents, over sin/cos of 4 variables and
 *          6 constants: little sharing, depth about log(n)
 *   dag    each new node is a sum of two or three products of earlier nodes
 *          picked at random (with coefficients, inverse powers and sin/cos):
 *          heavy sharing, as in Kane's equations
 *   chain  e = sin(e)*q + k*e, 20000 levels (80000 nodes, each level nested
 *          in the next): D and Dt run on an explicit stack, so the depth is not
 *          limited by the C stack
 *
 * Each case runs in a process of its own (fork), so "peak" is that case's
 * maximum resident set (ru_maxrss), from the empty core up.
 * Run with `make bench-sym`; bench/README.md records one run. */
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "expr.h"

enum { NVAR = 4, NCONST = 6 };

static Sym *vars[NVAR], *consts[NCONST];
static Ex *leaves[2 * NVAR + NCONST];
static int nleaves;

static uint64_t rng = 0x2545f4914f6cdd1dull;
static int pick(int n)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (int)(rng % (uint64_t)n);
}

static Sym *next_deriv(Sym *s)
{
    if (!s->deriv) {
        char name[64];
        snprintf(name, sizeof name, "%s'", s->name);
        s->deriv = sym_new(name, s->kind, s->order + 1, s->base);
    }
    return s->deriv;
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double peak_mb(void)
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return (double)u.ru_maxrss / 1024.0;           /* kilobytes on Linux */
}

/* a tree of about `budget` nodes; level alternates sums and products */
static Ex *tree(int budget, int level)
{
    if (budget <= 2)
        return leaves[pick(nleaves)];
    int k = 2 + pick(3);
    Ex *v[4];
    for (int i = 0; i < k; i++) {
        Ex *c = tree((budget - 1) / k, level + 1);
        if (level % 2 == 0)
            v[i] = ex_mul(ex_int(1 + pick(9)), c);
        else
            v[i] = pick(4) ? c : ex_powi(c, 2);
    }
    return level % 2 == 0 ? ex_addv(k, v) : ex_mulv(k, v);
}

/* a random DAG: every node is a sum of products of earlier ones (a sum of
 * sums would be flattened into one ever longer sum: that is not nesting) */
static Ex *dag(int target)
{
    Ex **pool = xmalloc((size_t)(target + nleaves + 1) * sizeof *pool);
    int n = 0;
    for (int i = 0; i < nleaves; i++)
        pool[n++] = leaves[i];
    size_t have = 0;
    while (have < (size_t)target) {
        Ex *t[3];
        int k = 2 + pick(2);
        for (int i = 0; i < k; i++) {
            Ex *a = pool[pick(n)], *b = pool[n - 1 - pick(n < 16 ? n : 16)];      /* a recent one */
            switch (pick(5)) {
            case 0: t[i] = ex_mul(ex_int(1 + pick(7)), ex_mul(a, b)); break;
            case 1: t[i] = ex_mul(a, ex_powi(b, -1)); break;
            case 2: t[i] = ex_mul(a, ex_fn1(pick(2) ? FN_SIN : FN_COS, b)); break;
            default: t[i] = ex_mul(a, b); break;
            }
        }
        pool[n++] = ex_addv(k, t);
        if (n % (target / 64 + 1) == 0)
            have = ex_dag_size(1, &pool[n - 1]);
    }
    Ex *root = pool[n - 1];
    free(pool);
    return root;
}

static Ex *chain(int depth)
{
    Ex *e = ex_sym(vars[0]);
    for (int i = 0; i < depth; i++)
        e = ex_add(ex_mul(ex_fn1(FN_SIN, e), ex_sym(vars[1 + i % 3])), ex_mul(ex_sym(consts[i % NCONST]), e));
    return e;
}

static void setup(void);

static void run(const char *name, Ex *(*make)(int), int size)
{
    fflush(stdout);
    pid_t pid = fork();
    if (pid < 0) {
        perror("fork");
        exit(1);
    }
    if (pid > 0) {
        int status;
        waitpid(pid, &status, 0);
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
            printf("       (the %s case failed: status %d)\n", name, status);
        return;
    }
    setup();
    int n0 = ex_node_count();
    double t0 = now();
    Ex *e = make(size);
    double tb = now() - t0;
    size_t ne = ex_dag_size(1, &e);
    printf("%-6s %8zu nodes  build %7.3f s, %8d created          peak %7.1f MB\n", name, ne, tb, ex_node_count() - n0,
           peak_mb());
    Ex *d[NVAR + 1];
    n0 = ex_node_count();
    t0 = now();
    for (int i = 0; i < NVAR; i++)
        d[i] = ex_diff(e, vars[i]);
    double td = now() - t0;
    printf("       D wrt %d vars  %7.3f s, %8d created, results %8zu nodes  peak %7.1f MB\n", NVAR, td,
           ex_node_count() - n0, ex_dag_size(NVAR, d), peak_mb());
    n0 = ex_node_count();
    t0 = now();
    d[NVAR] = ex_dt(e);
    double tt = now() - t0;
    printf("       Dt            %7.3f s, %8d created, result  %8zu nodes  peak %7.1f MB\n", tt, ex_node_count() - n0,
           ex_dag_size(1, d + NVAR), peak_mb());
    n0 = ex_node_count();
    t0 = now();
    Ex *again = ex_diff(e, vars[0]);
    printf("       D again (memo) %6.3f s, %8d created%s\n", now() - t0, ex_node_count() - n0,
           again == d[0] ? ", the same node" : ", A DIFFERENT NODE");
    printf("       total %d nodes created, %.0f bytes of peak memory per node\n", ex_node_count(),
           peak_mb() * 1048576.0 / ex_node_count());
    fflush(stdout);
    exit(0);
}

/* a tree of about n distinct nodes (hash-consing merges equal subtrees) */
static Ex *tree_of(int n)
{
    int budget = n;
    for (;;) {
        Ex *e = tree(budget, 0);
        size_t z = ex_dag_size(1, &e);
        if (z >= (size_t)n * 9 / 10)
            return e;
        budget = (int)((double)budget * (double)n / (double)z * 1.05);
    }
}

static void setup(void)
{
    ex_init();
    ex_set_deriv_hook(next_deriv);
    for (int i = 0; i < NVAR; i++) {
        char name[16];
        snprintf(name, sizeof name, "q%d", i + 1);
        vars[i] = sym_new(name, SYM_VAR, 0, NULL);
        leaves[nleaves++] = ex_fn1(FN_SIN, ex_sym(vars[i]));
        leaves[nleaves++] = ex_fn1(FN_COS, ex_sym(vars[i]));
    }
    for (int i = 0; i < NCONST; i++) {
        char name[16];
        snprintf(name, sizeof name, "k%d", i + 1);
        consts[i] = sym_new(name, SYM_CONST, 0, NULL);
        leaves[nleaves++] = ex_sym(consts[i]);
    }
}

int main(void)
{
    printf("symbolic core benchmark: D with respect to q1..q%d and Dt (q' from the hook)\n", NVAR);
    run("tree", tree_of, 10000);
    run("tree", tree_of, 100000);
    run("dag", dag, 10000);
    run("dag", dag, 100000);
    run("chain", chain, 20000);
    return 0;
}
