/* mech/tree.c - the particles and bodies of a system as one tree of bodies.  See tree.h. */
#include "tree.h"

#include <stdlib.h>
#include <string.h>

static Ex *apply(Ex *e) { return mech->apply ? mech->apply(e, mech->apply_ctx) : e; }

/* the speeds (indices into u) an expression depends on, through assigned names */
typedef struct SpeedScan {
    int nu;
    Sym **u;
    IdSet seen;             /* nodes visited */
    char *in;               /* in[r]: speed r found */
    int *slot;              /* speed index + 1 by symbol id, open addressing */
    size_t cap;
} SpeedScan;

static size_t sym_slot(SpeedScan *s, Sym *y)
{
    size_t j = ((size_t)(unsigned)y->id * 2654435761u) & (s->cap - 1);
    while (s->slot[j] && s->u[s->slot[j] - 1] != y)
        j = (j + 1) & (s->cap - 1);
    return j;
}

static void scan(SpeedScan *s, Ex *e)
{
    if (e->kind == EX_NUM || !idset_add(&s->seen, e->id))
        return;
    if (e->kind == EX_SYM) {
        Sym *y = e->u.sym;
        if (y->kind == SYM_NAME && y->def) {
            scan(s, y->def);
            return;
        }
        int r = s->slot[sym_slot(s, y)];
        if (r)
            s->in[r - 1] = 1;
        return;
    }
    Ex *pair[2];
    Ex *const *ops;
    int n = ex_operands(e, pair, &ops);
    for (int i = 0; i < n; i++)
        scan(s, ops[i]);
}

static void scan_vec(SpeedScan *s, Vec *v)
{
    for (int i = 0; v && i < v->n; i++)
        scan(s, v->t[i].c);
}

/* the joint's own speeds set to zero (through names that hide them) */
typedef struct Zero { const char *own; Sym **u; int nu; } Zero;

static Ex *zero_own(Sym *y, void *ctx)
{
    Zero *z = ctx;
    if (y->kind == SYM_NAME && y->def)
        return ex_subst(y->def, zero_own, ctx);
    for (int r = 0; r < z->nu; r++)
        if (z->own[r] && z->u[r] == y)
            return ex_zero;
    return NULL;
}

/* v with the joint's speeds zero is zero (v is linear in the speeds, so it depends on
 * none of the others): each component in N at random values of everything else */
static int only_own(Vec *v, Zero *z)
{
    Vec *vn;
    if (!vec_express(v, mech->N, &vn))
        return 0;
    for (int i = 0; i < vn->n; i++) {
        Ex *c = ex_subst(vn->t[i].c, zero_own, z);
        if (!ex_is_zero(c) && !expr_is_zero_numeric(c, 3))
            return 0;
    }
    return 1;
}

static const char *body_name(TreeBody *b) { return b->p ? b->p->name : b->b->name; }

int mech_tree(int nu, Sym **u, Tree **out)
{
    ObjSet *s = system_all();
    int n = s->n;
    if (n == 0)
        return mech_fail("the system has no particles or bodies");
    TreeBody *tb = arena_alloc((size_t)n * sizeof *tb);
    int **D = arena_alloc((size_t)n * sizeof *D), *nD = arena_alloc((size_t)n * sizeof *nD);
    SpeedScan sc = {nu, u, {0}, xcalloc((size_t)nu + 1, 1), NULL, 16};
    while (sc.cap < 2 * (size_t)nu + 2)
        sc.cap *= 2;
    sc.slot = xcalloc(sc.cap, sizeof *sc.slot);
    for (int r = 0; r < nu; r++) {
        size_t j = sym_slot(&sc, u[r]);
        if (!sc.slot[j])
            sc.slot[j] = r + 1;
    }
    int ok = 0;

    /* each object's velocity, angular velocity and speeds */
    for (int i = 0; i < n; i++) {
        TreeBody *b = &tb[i];
        b->p = s->v[i].p;
        b->b = s->v[i].b;
        b->cm = b->p ? b->p : b->b->cm;
        Ex *m = b->p ? b->p->mass : b->b->mass;
        if (!m) {
            mech_fail("'%s' has no mass", body_name(b));
            goto done;
        }
        b->mass = apply(m);
        b->inertia = b->b ? b->b->inertia : NULL;
        if (!b->cm || !point_velocity(b->cm, mech->N, &b->v))
            goto done;
        if (b->b && !frame_w(b->b, mech->N, &b->w))
            goto done;
        memset(sc.in, 0, (size_t)nu);
        idset_free(&sc.seen);
        scan_vec(&sc, b->v);
        scan_vec(&sc, b->w);
        D[i] = arena_alloc((size_t)(nu + 1) * sizeof **D);
        for (int r = 0; r < nu; r++)
            if (sc.in[r])
                D[i][nD[i]++] = r;
    }

    /* bodies in the order of their number of speeds (stable): a parent comes first */
    int *order = arena_alloc((size_t)n * sizeof *order);
    for (int i = 0; i < n; i++)
        order[i] = i;
    for (int i = 1; i < n; i++)             /* insertion sort: stable, and n is moderate */
        for (int j = i; j > 0 && nD[order[j - 1]] > nD[order[j]]; j--) {
            int t = order[j];
            order[j] = order[j - 1];
            order[j - 1] = t;
        }

    /* owner[r]: the body whose joint speed r is (the first body that moves with it) */
    int *owner = arena_alloc((size_t)(nu + 1) * sizeof *owner), *at = arena_alloc((size_t)n * sizeof *at);
    for (int r = 0; r < nu; r++)
        owner[r] = -1;
    char *mark = arena_alloc((size_t)nu + 1);
    Tree *t = arena_alloc(sizeof *t);
    t->b = arena_alloc((size_t)n * sizeof *t->b);
    for (int k = 0; k < n; k++) {
        int i = order[k];
        TreeBody *b = &tb[i];
        /* the parent: of the owners of this body's speeds, the one with the most speeds */
        int par = -1;
        for (int q = 0; q < nD[i]; q++) {
            int o = owner[D[i][q]];
            if (o >= 0 && (par < 0 || nD[o] > nD[par]))
                par = o;
        }
        memset(mark, 0, (size_t)nu);
        for (int q = 0; par >= 0 && q < nD[par]; q++)
            mark[D[par][q]] = 1;
        int inpar = 0;
        for (int q = 0; q < nD[i]; q++)
            inpar += mark[D[i][q]];
        if (par >= 0 && inpar != nD[par]) {
            mech_fail("'%s' does not move with all the speeds of '%s', whose joint it would follow; not a tree",
                      body_name(b), body_name(&tb[par]));
            goto done;
        }
        b->js = arena_alloc((size_t)(nD[i] + 1) * sizeof *b->js);
        for (int q = 0; q < nD[i]; q++) {
            int r = D[i][q];
            if (mark[r])
                continue;
            if (owner[r] >= 0) {
                mech_fail("the speed '%s' belongs to the joints of both '%s' and '%s'", u[r]->name,
                          body_name(&tb[owner[r]]), body_name(b));
                goto done;
            }
            b->js[b->nj++] = r;
        }
        for (int q = 0; q < b->nj; q++)
            owner[b->js[q]] = i;
        b->parent = par;                    /* an index into tb for now */
        at[i] = k;
        /* a particle turns with its parent */
        TreeBody *pb = par >= 0 ? &tb[par] : NULL;
        if (!b->b) {
            b->frame = pb ? pb->frame : mech->N;
            b->w = pb ? pb->w : vec_zero();
        } else
            b->frame = b->b;
        /* the motion relative to the parent: w - w_p and v - v_p - w_p x (cm - cm_p) */
        Vec *dw = b->w, *dv = b->v;
        if (pb) {
            Vec *r, *c;
            if (!point_position(b->cm, pb->cm, &r) || !vec_cross(pb->w, r, &c))
                goto done;
            dw = vec_sub(b->w, pb->w);
            dv = vec_sub(vec_sub(b->v, pb->v), c);
        }
        Zero z = {mark, u, nu};
        memset(mark, 0, (size_t)nu);
        for (int q = 0; q < b->nj; q++)
            mark[b->js[q]] = 1;
        if (!only_own(dw, &z) || !only_own(dv, &z)) {
            mech_fail("the motion of '%s' relative to %s%s%s depends on speeds of other joints; not a tree of joints",
                      body_name(b), pb ? "'" : "", pb ? body_name(pb) : mech->N->name, pb ? "'" : "");
            goto done;
        }
        b->pw = arena_alloc((size_t)(b->nj + 1) * sizeof *b->pw);
        b->pv = arena_alloc((size_t)(b->nj + 1) * sizeof *b->pv);
        for (int q = 0; q < b->nj; q++) {
            b->pw[q] = vec_diff(b->w, u[b->js[q]]);
            b->pv[q] = vec_diff(b->v, u[b->js[q]]);
        }
        t->b[k] = *b;
    }
    for (int r = 0; r < nu; r++)
        if (owner[r] < 0) {
            mech_fail("no body moves with the speed '%s'", u[r]->name);
            goto done;
        }
    for (int k = 0; k < n; k++)
        if (t->b[k].parent >= 0)
            t->b[k].parent = at[t->b[k].parent];
    t->n = n;
    *out = t;
    ok = 1;
done:
    idset_free(&sc.seen);
    free(sc.in);
    free(sc.slot);
    return ok;
}
