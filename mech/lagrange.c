/* mech/lagrange.c - Lagrange's method (language.md 7.3): the equations of the generalized
 * coordinates, formed as Kane's with the coordinates' rates as the speeds (d'Alembert) and the
 * potential's forces -D(U, qj) added; the check of K's variables; and the equations from the
 * kinetic energy as 7.3 writes them, an independent derivation for --check; and statics. */
#include "kane.h"

#include "objset.h"

static Ex *apply(Ex *e) { return mech->apply ? mech->apply(e, mech->apply_ctx) : e; }

/* a variable in e (explicit) that is neither a coordinate nor a coordinate's derivative */
static Sym *foreign_var(Ex *e, int nq, Sym **q, Sym **qd, IdSet *seen)
{
    if (!idset_add(seen, e->id))
        return NULL;
    if (e->kind == EX_SYM) {
        Sym *s = e->u.sym;
        for (int j = 0; j < nq && s->kind == SYM_VAR; j++)
            if (s == q[j] || s == qd[j])
                return NULL;
        return s->kind == SYM_VAR ? s : NULL;
    }
    Ex *pair[2];
    Ex *const *ops;
    int n = ex_operands(e, pair, &ops);
    for (int i = 0; i < n; i++) {
        Sym *b = foreign_var(ops[i], nq, q, qd, seen);
        if (b)
            return b;
    }
    return NULL;
}

int lagrange_dynamics(int nq, Sym **q, Sym **qd, Ex *U, Ex ***out)
{
    ObjSet *s = system_all();
    Ex *K;
    if (!set_kinetic_energy(s, &K))
        return 0;
    IdSet seen = {0};
    Sym *bad = foreign_var(ex_explicit(apply(K)), nq, q, qd, &seen);
    idset_free(&seen);
    if (bad)
        return mech_fail("kinetic energy depends on '%s', which is not a generalized coordinate", bad->base->name);
    /* with the coordinates' derivatives as the speeds, Kane's generalized inertia forces
     * are Dt(D(K, qj')) - D(K, qj) and its active forces are the Qj */
    Ex **res;
    if (!kane_dynamics(nq, qd, &res))
        return 0;
    if (U)
        for (int j = 0; j < nq; j++)
            res[j] = apply(ex_add(res[j], ex_diff(U, q[j])));
    *out = res;
    return 1;
}

int lagrange_kinetic_vars_ok(int nq, Sym **q, Sym **qd)
{
    ObjSet *s = system_all();
    IdSet seen = {0};
    Sym *bad = NULL;
    int ok = 1;
    for (int i = 0; i < s->n && ok && !bad; i++) {
        MObj *o = &s->v[i];
        Ex *m;
        Vec *v, *vN, *w = NULL, *wN = NULL;
        Dyad *I = NULL, *IN = NULL;
        ok = obj_mass(o, &m) && point_velocity(obj_point(o), mech->N, &v) && vec_express(vec_apply(v), mech->N, &vN) &&
             (!o->b || (obj_inertia(o, &I) && frame_w(o->b, mech->N, &w) && vec_express(vec_apply(w), mech->N, &wN) &&
                        dyad_express(I, mech->N, &IN)));
        if (!ok)
            break;
        bad = foreign_var(ex_explicit(apply(m)), nq, q, qd, &seen);
        for (int k = 0; k < vN->n && !bad; k++)
            bad = foreign_var(ex_explicit(apply(vN->t[k].c)), nq, q, qd, &seen);
        for (int k = 0; wN && k < wN->n && !bad; k++)
            bad = foreign_var(ex_explicit(apply(wN->t[k].c)), nq, q, qd, &seen);
        for (int k = 0; IN && k < IN->n && !bad; k++)
            bad = foreign_var(ex_explicit(apply(IN->t[k].c)), nq, q, qd, &seen);
    }
    idset_free(&seen);
    return ok && !bad;
}

int lagrange_dynamics_energy(int nq, Sym **q, Sym **qd, Ex *U, Ex ***out)
{
    ObjSet *s = system_all();
    Ex *K;
    if (!set_kinetic_energy(s, &K))
        return 0;
    K = ex_explicit(apply(K));
    PtrVec *Q = arena_alloc((size_t)nq * sizeof *Q);        /* the terms of Q[j] */
    if (!kane_active(nq, qd, Q))                            /* Qj: Kane's F_r with u_j = qj' */
        return 0;
    Ex **res = arena_alloc((size_t)nq * sizeof *res);
    for (int j = 0; j < nq; j++) {
        Ex *p = ex_diff(K, qd[j]);
        Ex *e = ex_sub(apply(ex_dt(p)), ex_diff(K, q[j]));
        if (U)
            e = ex_add(e, ex_diff(U, q[j]));
        res[j] = apply(ex_sub(e, ex_addv(Q[j].n, (Ex **)Q[j].v)));
    }
    *out = res;
    return 1;
}

int lagrange_statics(int nq, Sym **q, Sym **qd, Ex *U, Ex ***out)
{
    Ex **res;
    if (!kane_statics(nq, qd, &res))                        /* -Qj at rest */
        return 0;
    if (U)
        for (int j = 0; j < nq; j++)
            res[j] = apply(ex_add(res[j], kane_at_rest(ex_diff(U, q[j]), nq, qd)));
    *out = res;
    return 1;
}
