/* mech/dyn.c - point kinematics, forces and torques, the quantities of a set
 * of particles and bodies (language.md 7.8), GetDynamics, and Kane's and
 * Lagrange's methods (7.1-7.3). */
#include "mech.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static Ex *apply(Ex *e) { return mech->apply ? mech->apply(e, mech->apply_ctx) : e; }

/* ---- positions, velocities, accelerations ---- */

static int fixed_in_newtonian(Point *p)
{
    return p->fixed_in && p->fixed_in->newtonian;
}

/* p's position from the root of its chain of `from` links */
static Point *chain_root(Point *p, Vec **pos)
{
    Vec *s = vec_zero();
    int guard = 0;
    while (p->from && guard++ < 100000) {
        s = vec_add(s, p->pos);
        p = p->from;
    }
    *pos = s;
    return p;
}

int point_position(Point *p, Point *o, Vec **out)
{
    if (p == o) {
        *out = vec_zero();
        return 1;
    }
    Vec *pp, *po;
    Point *rp = chain_root(p, &pp), *ro = chain_root(o, &po);
    if (rp != ro)
        return mech_fail_on(&p->kin_reported, "position of '%s' from '%s' is not known", p->name, o->name);
    *out = vec_apply(vec_sub(pp, po));
    return 1;
}

static int velocity_in_n(Point *p, Frame *f, Vec **out);

int point_velocity(Point *p, Frame *f, Vec **out)
{
    if (f->newtonian) {
        /* The velocity in N comes from the point P is translated from, or from the origin of
         * the frame P is fixed in; those may lead back to P (Bo translated from P, with P fixed
         * in B and never translated): then it is not known, instead of a recursion without end */
        if (p->vel_busy)
            return mech_fail_on(&p->kin_reported, "velocity of '%s' in '%s' is not known; use %s.Translate(...) or %s.SetVelocity(...)",
                                p->name, f->name, p->name, p->name);
        p->vel_busy = 1;
        int ok = velocity_in_n(p, f, out);
        p->vel_busy = 0;
        return ok;
    }
    {
        /* v_P_A = v_P_N - v_Ao_N - w_A_N x p_Ao_P */
        Vec *vp, *vo, *w, *r, *c;
        if (!f->origin || !point_velocity(p, mech->N, &vp) || !point_velocity(f->origin, mech->N, &vo) ||
            !frame_w(f, mech->N, &w) || !point_position(p, f->origin, &r) || !vec_cross(w, r, &c))
            return 0;
        *out = vec_sub(vec_sub(vp, vo), c);
        return 1;
    }
}

static int velocity_in_n(Point *p, Frame *f, Vec **out)
{
    if (p->v) {
        *out = vec_apply(p->v);
        return 1;
    }
    if (fixed_in_newtonian(p)) {
        *out = vec_zero();
        return 1;
    }
    if (p->from) {
        if (p->vc && p->vc_gen == mech->kin_gen) {
            *out = p->vc;
            return 1;
        }
        Vec *vo, *d;
        if (!point_velocity(p->from, f, &vo) || !vec_dt(vec_apply(p->pos), f, &d))
            return 0;
        *out = p->vc = vec_apply(vec_add(vo, d));
        p->vc_gen = mech->kin_gen;
        return 1;
    }
    /* a point fixed in a frame whose origin moves: two-point formula */
    if (p->fixed_in && p->fixed_in->origin && p->fixed_in->origin != p) {
        Vec *vo, *r, *w, *c;
        Point *o = p->fixed_in->origin;
        if (point_position(p, o, &r) && point_velocity(o, f, &vo) && frame_w(p->fixed_in, f, &w) && vec_cross(w, r, &c)) {
            *out = vec_apply(vec_add(vo, c));
            return 1;
        }
    }
    return mech_fail_on(&p->kin_reported, "velocity of '%s' in '%s' is not known; use %s.Translate(...) or %s.SetVelocity(...)", p->name,
                     f->name, p->name, p->name);
}

int point_acceleration(Point *p, Frame *f, Vec **out)
{
    if (!f->newtonian) {
        /* a_P_A> = Dt(v_P_A>, A) (language.md 4.2) */
        Vec *v;
        if (!point_velocity(p, f, &v) || !vec_dt(v, f, out))
            return 0;
        *out = vec_apply(*out);
        return 1;
    }
    if (p->a) {
        *out = vec_apply(p->a);
        return 1;
    }
    if (fixed_in_newtonian(p) && !p->v) {
        *out = vec_zero();
        return 1;
    }
    if (p->translated && p->ac && p->ac_gen == mech->kin_gen) {
        *out = p->ac;
        return 1;
    }
    Vec *v;
    if (p->translated && p->from) {
        /* a_P = a_from + the second derivative of the position, the velocity's parts kept */
        Vec *ao, *d, *dd;
        if (!point_acceleration(p->from, f, &ao) || !vec_dt(vec_apply(p->pos), f, &d) || !vec_dt(d, f, &dd))
            return 0;
        *out = vec_apply(vec_add(ao, dd));
    } else {
        if (!point_velocity(p, f, &v) || !vec_dt(v, f, out))
            return 0;
        *out = vec_apply(*out);
    }
    if (p->translated) {
        p->ac = *out;
        p->ac_gen = mech->kin_gen;
    }
    return 1;
}

/* ---- forces and torques ---- */

/* Forces and torques are records per (on, from), found through a hash of the two ids
 * (slots hold index + 1 in mech->forces / mech->torques; arena tables grown at load 1/2),
 * so a model with thousands of bodies does not scan the list per AddForce. */
static size_t pair_hash(int a, int b)
{
    uint64_t h = (uint64_t)(unsigned)a * 0x9e3779b97f4a7c15u ^ (uint64_t)(unsigned)b * 0xc2b2ae3d27d4eb4fu;
    return (size_t)(h ^ (h >> 31));
}

static int force_key(int i, int *a, int *b)
{
    Force *f = mech->forces.v[i];
    *a = f->on->id;
    *b = f->from ? f->from->id : 0;
    return i;
}

static int torque_key(int i, int *a, int *b)
{
    Torque *t = mech->torques.v[i];
    *a = t->on->id;
    *b = t->from ? t->from->id : 0;
    return i;
}

/* the slot of (a, b): holds index + 1 of its record, or 0 where a new one goes */
static int *rec_slot(int **slot, size_t *cap, int n, int (*key)(int, int *, int *), int a, int b)
{
    if (2 * ((size_t)n + 1) > *cap) {
        size_t nc = *cap ? 2 * *cap : 64;
        int *ns = arena_alloc(nc * sizeof *ns);
        for (int i = 0; i < n; i++) {
            int ka, kb;
            key(i, &ka, &kb);
            size_t j = pair_hash(ka, kb) & (nc - 1);
            while (ns[j])
                j = (j + 1) & (nc - 1);
            ns[j] = i + 1;
        }
        *slot = ns;
        *cap = nc;
    }
    size_t j = pair_hash(a, b) & (*cap - 1);
    for (; (*slot)[j]; j = (j + 1) & (*cap - 1)) {
        int ka, kb;
        key((*slot)[j] - 1, &ka, &kb);
        if (ka == a && kb == b)
            break;
    }
    return &(*slot)[j];
}

static Force *force_rec(Point *on, Point *from)
{
    int *sl = rec_slot(&mech->fslot, &mech->fcap, mech->forces.n, force_key, on->id, from ? from->id : 0);
    if (*sl)
        return mech->forces.v[*sl - 1];
    Force *f = arena_alloc(sizeof *f);
    f->on = on;
    f->from = from;
    f->F = vec_zero();
    vec_push(&mech->forces, f);
    *sl = mech->forces.n;
    return f;
}

void add_force(Point *on, Point *from, Vec *F)
{
    Force *f = force_rec(on, from);
    f->F = vec_add(f->F, F);
}

Vec *point_force(Point *p, Point *from)
{
    return vec_apply(force_rec(p, from)->F);
}

static Torque *torque_rec(Frame *on, Frame *from)
{
    int *sl = rec_slot(&mech->tslot, &mech->tcap, mech->torques.n, torque_key, on->id, from ? from->id : 0);
    if (*sl)
        return mech->torques.v[*sl - 1];
    Torque *t = arena_alloc(sizeof *t);
    t->on = on;
    t->from = from;
    t->T = vec_zero();
    vec_push(&mech->torques, t);
    *sl = mech->torques.n;
    return t;
}

void add_torque(Frame *on, Frame *from, Vec *T)
{
    Torque *t = torque_rec(on, from);
    t->T = vec_add(t->T, T);
}

Vec *frame_torque(Frame *b, Frame *from) { return vec_apply(torque_rec(b, from)->T); }

/* ---- sets of objects ---- */

ObjSet *system_all(void)
{
    ObjSet *s = arena_alloc(sizeof *s);
    s->all = 1;
    s->v = arena_alloc((size_t)(mech->points.n + mech->frames.n + 1) * sizeof *s->v);
    for (int i = 0; i < mech->points.n; i++) {
        Point *p = mech->points.v[i];
        if (p->particle)
            s->v[s->n++] = (MObj){p, NULL};
    }
    for (int i = 0; i < mech->frames.n; i++) {
        Frame *f = mech->frames.v[i];
        if (f->body)
            s->v[s->n++] = (MObj){NULL, f};
    }
    return s;
}

static const char *obj_name(MObj *o) { return o->p ? o->p->name : o->b->name; }

static int obj_mass(MObj *o, Ex **m)
{
    Ex *x = o->p ? o->p->mass : o->b->mass;
    if (!x) {
        /* silent after a failed SetMass, and once reported (mech_err_reported sets the flag) */
        return mech_fail_on(o->p ? &o->p->mass_failed : &o->b->mass_failed, "'%s' has no mass; use %s.SetMass(...) first",
                            obj_name(o), obj_name(o));
    }
    *m = apply(x);
    return 1;
}

/* the mass centre point of an object */
static Point *obj_point(MObj *o) { return o->p ? o->p : o->b->cm; }

static int obj_inertia(MObj *o, Dyad **I)
{
    if (!o->b->inertia) {
        *I = dyad_zero();
        return 1;
    }
    *I = o->b->inertia;
    return 1;
}

int set_mass(ObjSet *s, Ex **out)
{
    Ex *m = ex_zero;
    for (int i = 0; i < s->n; i++) {
        Ex *x;
        if (!obj_mass(&s->v[i], &x))
            return 0;
        m = ex_add(m, x);
    }
    *out = m;
    return 1;
}

int set_kinetic_energy(ObjSet *s, Ex **out)
{
    Ex *K = ex_zero;
    for (int i = 0; i < s->n; i++) {
        MObj *o = &s->v[i];
        Ex *m, *vv;
        Vec *v;
        if (!obj_mass(o, &m) || !point_velocity(obj_point(o), mech->N, &v) || !vec_dot(v, v, &vv))
            return 0;
        K = ex_add(K, ex_mul(ex_rat(1, 2), ex_mul(m, vv)));
        if (o->b) {
            Dyad *I;
            Vec *w, *Iw;
            Ex *wIw;
            if (!obj_inertia(o, &I) || !frame_w(o->b, mech->N, &w) || !dyad_dot_vec(I, w, &Iw) || !vec_dot(w, Iw, &wIw))
                return 0;
            K = ex_add(K, ex_mul(ex_rat(1, 2), wIw));
        }
    }
    *out = K;
    return 1;
}

int set_linear_momentum(ObjSet *s, Vec **out)
{
    Vec *L = vec_zero();
    for (int i = 0; i < s->n; i++) {
        Ex *m;
        Vec *v;
        if (!obj_mass(&s->v[i], &m) || !point_velocity(obj_point(&s->v[i]), mech->N, &v))
            return 0;
        L = vec_add(L, vec_scale(v, m));
    }
    *out = L;
    return 1;
}

int set_angular_momentum(ObjSet *s, Point *o, Vec **out)
{
    Vec *H = vec_zero();
    for (int i = 0; i < s->n; i++) {
        MObj *ob = &s->v[i];
        Ex *m;
        Vec *v, *r, *c;
        if (!obj_mass(ob, &m) || !point_velocity(obj_point(ob), mech->N, &v) ||
            !point_position(obj_point(ob), o, &r) || !vec_cross(r, vec_scale(v, m), &c))
            return 0;
        H = vec_add(H, c);
        if (ob->b) {
            Dyad *I;
            Vec *w, *Iw;
            if (!obj_inertia(ob, &I) || !frame_w(ob->b, mech->N, &w) || !dyad_dot_vec(I, w, &Iw))
                return 0;
            H = vec_add(H, Iw);
        }
    }
    *out = H;
    return 1;
}

int set_cm_position(ObjSet *s, Point *o, Vec **out)
{
    Vec *r = vec_zero();
    Ex *M = ex_zero;
    for (int i = 0; i < s->n; i++) {
        Ex *m;
        Vec *p;
        if (!obj_mass(&s->v[i], &m) || !point_position(obj_point(&s->v[i]), o, &p))
            return 0;
        r = vec_add(r, vec_scale(p, m));
        M = ex_add(M, m);
    }
    if (ex_is_zero(M))
        return mech_fail("the mass centre of a set with no mass is not defined");
    *out = vec_scale(r, ex_powi(M, -1));
    return 1;
}

int set_gravity_potential(ObjSet *s, Vec *g, Point *o, Ex **out)
{
    Ex *U = ex_zero;
    for (int i = 0; i < s->n; i++) {
        Ex *m, *d;
        Vec *p;
        if (!obj_mass(&s->v[i], &m) || !point_position(obj_point(&s->v[i]), o, &p) || !vec_dot(g, p, &d))
            return 0;
        U = ex_sub(U, ex_mul(m, d));
    }
    *out = U;
    return 1;
}

/* does the set hold the point (a particle, or a point fixed in a body of the set)? */
static int holds_point(ObjSet *s, Point *p)
{
    if (!p)
        return 0;
    for (int i = 0; i < s->n; i++) {
        if (s->v[i].p == p)
            return 1;
        if (s->v[i].b && (p->fixed_in == s->v[i].b || p->body == s->v[i].b))
            return 1;
    }
    return 0;
}

static int holds_frame(ObjSet *s, Frame *f)
{
    for (int i = 0; f && i < s->n; i++)
        if (s->v[i].b == f)
            return 1;
    return 0;
}

/* every applied force on the set: each force record contributes F on `on`
 * and -F on `from`; pairs inside the set cancel when `cancel` */
typedef int (*ForceFn)(Point *at, Vec *F, void *ctx);
typedef int (*TorqueFn)(Frame *on, Vec *T, void *ctx);

static int each_force(ObjSet *s, int cancel, ForceFn ff, TorqueFn tf, void *ctx)
{
    for (int i = 0; i < mech->forces.n; i++) {
        Force *f = mech->forces.v[i];
        if (vec_is_zero(f->F))
            continue;
        Vec *F = vec_apply(f->F);
        int on = holds_point(s, f->on), from = f->from && holds_point(s, f->from);
        if (cancel && on && from)
            continue;
        if (on && !ff(f->on, F, ctx))
            return 0;
        if (from && !ff(f->from, vec_scale(F, ex_int(-1)), ctx))
            return 0;
    }
    for (int i = 0; i < mech->torques.n; i++) {
        Torque *t = mech->torques.v[i];
        if (vec_is_zero(t->T))
            continue;
        Vec *T = vec_apply(t->T);
        int on = holds_frame(s, t->on) || s->all, from = t->from && (holds_frame(s, t->from) || (s->all && !t->from->newtonian));
        if (cancel && on && from)
            continue;
        if (on && !tf(t->on, T, ctx))
            return 0;
        if (from && !tf(t->from, vec_scale(T, ex_int(-1)), ctx))
            return 0;
    }
    return 1;
}

typedef struct Acc { Vec *v; Ex *s; Point *o; Sym *u; } Acc;

static int sum_force(Point *at, Vec *F, void *ctx)
{
    (void)at;
    Acc *a = ctx;
    a->v = vec_add(a->v, F);
    return 1;
}
static int skip_torque(Frame *on, Vec *T, void *ctx)
{
    (void)on;
    (void)T;
    (void)ctx;
    return 1;
}

int set_resultant_force(ObjSet *s, Vec **out)
{
    Acc a = {vec_zero(), NULL, NULL, NULL};
    if (!each_force(s, 1, sum_force, skip_torque, &a))
        return 0;
    *out = a.v;
    return 1;
}

static int moment_force(Point *at, Vec *F, void *ctx)
{
    Acc *a = ctx;
    if (at == a->o)
        return 1;
    Vec *r, *c;
    if (!point_position(at, a->o, &r) || !vec_cross(r, F, &c))
        return 0;
    a->v = vec_add(a->v, c);
    return 1;
}
static int moment_torque(Frame *on, Vec *T, void *ctx)
{
    (void)on;
    Acc *a = ctx;
    a->v = vec_add(a->v, T);
    return 1;
}

int set_resultant_moment(ObjSet *s, Point *o, Vec **out)
{
    Acc a = {vec_zero(), NULL, o, NULL};
    if (!each_force(s, 1, moment_force, moment_torque, &a))
        return 0;
    *out = a.v;
    return 1;
}

static int power_force(Point *at, Vec *F, void *ctx)
{
    Acc *a = ctx;
    Vec *v;
    Ex *d;
    if (!point_velocity(at, mech->N, &v) || !vec_dot(F, v, &d))
        return 0;
    a->s = ex_add(a->s, d);
    return 1;
}
static int power_torque(Frame *on, Vec *T, void *ctx)
{
    Acc *a = ctx;
    Vec *w;
    Ex *d;
    if (!frame_w(on, mech->N, &w) || !vec_dot(T, w, &d))
        return 0;
    a->s = ex_add(a->s, d);
    return 1;
}

int set_power(ObjSet *s, Ex **out)
{
    /* an action-reaction pair inside the set does work: Dot(F>, v_P_N> - v_O_N>) (language.md 7.8),
     * so pairs are not cancelled as they are for the resultant */
    Acc a = {NULL, ex_zero, NULL, NULL};
    if (!each_force(s, 0, power_force, power_torque, &a))
        return 0;
    *out = a.s;
    return 1;
}

int set_dynamics(ObjSet *s, Vec **out)
{
    Vec *D = vec_zero();
    for (int i = 0; i < s->n; i++) {
        Ex *m;
        Vec *acc;
        if (!obj_mass(&s->v[i], &m) || !point_acceleration(obj_point(&s->v[i]), mech->N, &acc))
            return 0;
        D = vec_add(D, vec_scale(acc, m));
    }
    Vec *F;
    if (!set_resultant_force(s, &F))
        return 0;
    *out = vec_sub(D, F);
    return 1;
}

/* I.alf + w x I.w of a body */
static int euler_terms(Frame *b, Vec **out)
{
    Dyad *I = b->inertia ? b->inertia : dyad_zero();
    Vec *w, *alf, *Ia, *Iw, *c;
    if (!frame_w(b, mech->N, &w) || !frame_alf(b, mech->N, &alf) || !dyad_dot_vec(I, alf, &Ia) ||
        !dyad_dot_vec(I, w, &Iw) || !vec_cross(w, Iw, &c))
        return 0;
    *out = vec_add(Ia, c);
    return 1;
}

int set_dynamics_moment(ObjSet *s, Point *o, Vec **out)
{
    Vec *D = vec_zero();
    for (int i = 0; i < s->n; i++) {
        MObj *ob = &s->v[i];
        Point *cm = obj_point(ob);
        if (cm != o) {
            Ex *m;
            Vec *acc, *r, *c;
            if (!obj_mass(ob, &m) || !point_acceleration(cm, mech->N, &acc) || !point_position(cm, o, &r) ||
                !vec_cross(r, vec_scale(acc, m), &c))
                return 0;
            D = vec_add(D, c);
        }
        if (ob->b) {
            Vec *e;
            if (!euler_terms(ob->b, &e))
                return 0;
            D = vec_add(D, e);
        }
    }
    Vec *M;
    if (!set_resultant_moment(s, o, &M))
        return 0;
    *out = vec_sub(D, M);
    return 1;
}

/* ---- Kane's method ---- */

/* every derivative of a variable in v must be a speed (or defined); seen: the nodes already
 * checked (a velocity is a DAG that shares most of its nodes, a walk of its tree is not
 * linear in its size) */
static int check_speeds(Ex *e, int nu, Sym **u, Sym **bad, IdSet *seen)
{
    if (e->kind == EX_NUM || !idset_add(seen, e->id))
        return 1;
    switch (e->kind) {
    case EX_NUM: return 1;
    case EX_SYM: {
        Sym *s = e->u.sym;
        if (s->kind == SYM_NAME && s->def)
            return check_speeds(s->def, nu, u, bad, seen);
        if (s->kind != SYM_VAR || s->order < 1)
            return 1;
        for (int i = 0; i < nu; i++)
            if (u[i] == s)
                return 1;
        /* a derivative of a speed's base above the speed is fine (accelerations) */
        *bad = s;
        return 0;
    }
    case EX_ADD:
        for (int i = 0; i < e->u.add.n; i++)
            if (!check_speeds(e->u.add.terms[i], nu, u, bad, seen))
                return 0;
        return 1;
    case EX_MUL:
        for (int i = 0; i < e->u.mul.n; i++)
            if (!check_speeds(e->u.mul.bases[i], nu, u, bad, seen))
                return 0;
        return 1;
    case EX_POW: return check_speeds(e->u.pow.base, nu, u, bad, seen) && check_speeds(e->u.pow.exp, nu, u, bad, seen);
    case EX_FN:
        for (int i = 0; i < e->u.fn.n; i++)
            if (!check_speeds(e->u.fn.args[i], nu, u, bad, seen))
                return 0;
        return 1;
    }
    return 1;
}

static int velocity_in_speeds(Point *p, Vec *v, int nu, Sym **u)
{
    IdSet seen = {0};
    for (int i = 0; i < v->n; i++) {
        Sym *bad;
        if (!check_speeds(v->t[i].c, nu, u, &bad, &seen)) {
            idset_free(&seen);
            return mech_fail("velocity of '%s' in '%s' contains '%s', which is neither a generalized speed nor defined; "
                             "add %s = u1 or SetGeneralizedSpeed(%s)", p->name, mech->N->name, bad->name, bad->name, bad->name);
        }
    }
    idset_free(&seen);
    return 1;
}

typedef struct KaneCtx { int nu; Sym **u; PtrVec *F; } KaneCtx;   /* F[r]: the terms of F_r */

static int kane_force(Point *at, Vec *F, void *ctx)
{
    KaneCtx *k = ctx;
    Vec *v;
    if (!point_velocity(at, mech->N, &v))
        return 0;
    for (int r = 0; r < k->nu; r++) {
        Ex *d;
        if (!vec_dot(F, vec_diff(v, k->u[r]), &d))
            return 0;
        vec_push(&k->F[r], d);
    }
    return 1;
}

static int kane_torque(Frame *on, Vec *T, void *ctx)
{
    KaneCtx *k = ctx;
    Vec *w;
    if (!frame_w(on, mech->N, &w))
        return 0;
    for (int r = 0; r < k->nu; r++) {
        Ex *d;
        if (!vec_dot(T, vec_diff(w, k->u[r]), &d))
            return 0;
        vec_push(&k->F[r], d);
    }
    return 1;
}

/* Kane's m*a.v_r of the objects, grouped.  Each pair of a term of a_cm (c_a times a unit
 * vector) and a term of the partial velocity v_r (c_v times a unit vector) contributes
 * m*c_a*c_v*(unit . unit); the objects whose accelerations and partial velocities share
 * that pair (the links below a joint of a chain) add their masses first, so the pair gives
 * one term with a composite mass instead of one term per object: O(n^2) terms instead of
 * O(n^3) for a chain of n links with masses of their own (issue 18).  With equal masses
 * the terms are the ones the objects' sum merged into before. */
typedef struct KGroup { int r; VTerm a, v; int first, last; } KGroup;
typedef struct KMass { Ex *m; int next; } KMass;
typedef struct KTab {
    KGroup *g; int ng, capg;
    KMass *m; int nm, capm;
    int *slot; size_t cap;          /* group index + 1, open addressing, load <= 1/2 */
} KTab;

static size_t kgroup_hash(int r, const VTerm *a, const VTerm *v)
{
    uint64_t h = (uint64_t)(unsigned)r * 0x9e3779b97f4a7c15u;
    h ^= (uint64_t)a->f->id * 0xff51afd7ed558ccdu + (uint64_t)a->i + ((uint64_t)(unsigned)a->c->id << 2);
    h *= 0xc4ceb9fe1a85ec53u;
    h ^= (uint64_t)v->f->id * 0xff51afd7ed558ccdu + (uint64_t)v->i + ((uint64_t)(unsigned)v->c->id << 2);
    h *= 0x9e3779b97f4a7c15u;
    return (size_t)(h ^ (h >> 29));
}

static int kgroup_same(const KGroup *g, int r, const VTerm *a, const VTerm *v)
{
    return g->r == r && g->a.f == a->f && g->a.i == a->i && g->a.c == a->c &&
           g->v.f == v->f && g->v.i == v->i && g->v.c == v->c;
}

static void ktab_add(KTab *t, int r, const VTerm *a, const VTerm *v, Ex *m)
{
    if (2 * ((size_t)t->ng + 1) > t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 1024;
        int *slot = xcalloc(cap, sizeof *slot);
        for (int i = 0; i < t->ng; i++) {
            size_t j = kgroup_hash(t->g[i].r, &t->g[i].a, &t->g[i].v) & (cap - 1);
            while (slot[j])
                j = (j + 1) & (cap - 1);
            slot[j] = i + 1;
        }
        free(t->slot);
        t->slot = slot;
        t->cap = cap;
    }
    size_t j = kgroup_hash(r, a, v) & (t->cap - 1);
    while (t->slot[j] && !kgroup_same(&t->g[t->slot[j] - 1], r, a, v))
        j = (j + 1) & (t->cap - 1);
    if (t->nm == t->capm) {
        t->capm = t->capm ? 2 * t->capm : 1024;
        t->m = xrealloc(t->m, (size_t)t->capm * sizeof *t->m);
    }
    t->m[t->nm] = (KMass){m, -1};
    if (!t->slot[j]) {
        if (t->ng == t->capg) {
            t->capg = t->capg ? 2 * t->capg : 1024;
            t->g = xrealloc(t->g, (size_t)t->capg * sizeof *t->g);
        }
        t->g[t->ng] = (KGroup){r, *a, *v, t->nm, t->nm};
        t->slot[j] = ++t->ng;
    } else {
        KGroup *g = &t->g[t->slot[j] - 1];
        t->m[g->last].next = t->nm;
        g->last = t->nm;
    }
    t->nm++;
}

/* the grouped terms, in the order the pairs first appeared, pushed onto Kt[r] */
static int ktab_terms(KTab *t, PtrVec *Kt)
{
    PtrVec ms = {0};
    for (int i = 0; i < t->ng; i++) {
        KGroup *g = &t->g[i];
        Ex *d;
        if (g->a.f == g->v.f)
            d = g->a.i == g->v.i ? ex_one : ex_zero;
        else {
            Ex *R[3][3];
            if (!frame_rotation(g->a.f, g->v.f, R))
                return 0;
            d = R[g->a.i][g->v.i];
        }
        if (ex_is_zero(d))
            continue;
        ms.n = 0;
        for (int k = g->first; k >= 0; k = t->m[k].next)
            vec_push(&ms, t->m[k].m);
        Ex *m = ms.n == 1 ? ms.v[0] : ex_addv(ms.n, (Ex **)ms.v);
        vec_push(&Kt[g->r], ex_mulv(4, (Ex *[]){m, g->a.c, g->v.c, d}));
    }
    return 1;
}

static void ktab_free(KTab *t)
{
    free(t->g);
    free(t->m);
    free(t->slot);
}

int kane_dynamics(int nu, Sym **u, Ex ***out)
{
    ObjSet *s = system_all();
    PtrVec *Kt = arena_alloc((size_t)nu * sizeof *Kt);      /* the terms of K[r], summed once */
    PtrVec *Ft = arena_alloc((size_t)nu * sizeof *Ft);      /* and of F[r] */
    KTab kt = {0};
    int ok = 0;
    for (int i = 0; i < s->n; i++) {
        MObj *o = &s->v[i];
        Point *cm = obj_point(o);
        Ex *m;
        Vec *v, *acc;
        if (!obj_mass(o, &m) || !point_velocity(cm, mech->N, &v) || !velocity_in_speeds(cm, v, nu, u) ||
            !point_acceleration(cm, mech->N, &acc))
            goto done;
        for (int r = 0; r < nu; r++) {
            Vec *pv = vec_diff(v, u[r]);
            for (int j = 0; j < acc->n; j++)
                for (int k = 0; k < pv->n; k++)
                    ktab_add(&kt, r, &acc->t[j], &pv->t[k], m);
        }
        if (o->b) {
            Vec *w, *e;
            if (!frame_w(o->b, mech->N, &w) || !euler_terms(o->b, &e))
                goto done;
            for (int r = 0; r < nu; r++) {
                Ex *d;
                Vec *pw = vec_diff(w, u[r]);
                if (vec_is_zero(pw))
                    continue;
                if (!vec_dot(e, pw, &d))
                    goto done;
                vec_push(&Kt[r], d);
            }
        }
    }
    if (!ktab_terms(&kt, Kt))
        goto done;
    /* the applied forces, each action and reaction on both of its objects (no cancelling:
     * a pair contributes through the difference of the partial velocities) */
    KaneCtx kc = {nu, u, Ft};
    for (int i = 0; i < mech->forces.n; i++) {
        Force *f = mech->forces.v[i];
        if (vec_is_zero(f->F))
            continue;
        Vec *FF = vec_apply(f->F);
        /* a reaction on a point whose velocity is unknown and that has no mass cannot move with u */
        if (!kane_force(f->on, FF, &kc) || (f->from && !kane_force(f->from, vec_scale(FF, ex_int(-1)), &kc)))
            goto done;
    }
    for (int i = 0; i < mech->torques.n; i++) {
        Torque *t = mech->torques.v[i];
        if (vec_is_zero(t->T))
            continue;
        Vec *T = vec_apply(t->T);
        if (!kane_torque(t->on, T, &kc) || (t->from && !kane_torque(t->from, vec_scale(T, ex_int(-1)), &kc)))
            goto done;
    }
    Ex **res = arena_alloc((size_t)nu * sizeof *res);
    for (int r = 0; r < nu; r++) {
        Ex *K = ex_addv(Kt[r].n, (Ex **)Kt[r].v), *F = ex_addv(Ft[r].n, (Ex **)Ft[r].v);
        res[r] = apply(ex_sub(K, F));
    }
    *out = res;
    ok = 1;
done:
    ktab_free(&kt);
    return ok;
}

/* Gibbs-Appell's equations, for mgc --check: the partial derivatives of the Gibbs
 * function S = sum m*a.a/2 (+ alf.I.alf/2 + alf.(w x I.w) per body) with respect to the
 * accelerations ud[r] = u_r', minus the generalized forces formed with the partial
 * accelerations da/du_r' and dalf/du_r' (not with partial velocities, as Kane's are). */
int appell_dynamics(int nu, Sym **ud, Ex ***out)
{
    ObjSet *s = system_all();
    PtrVec *Kt = arena_alloc((size_t)nu * sizeof *Kt);
    for (int i = 0; i < s->n; i++) {
        MObj *o = &s->v[i];
        Ex *m;
        Vec *acc;
        if (!obj_mass(o, &m) || !point_acceleration(obj_point(o), mech->N, &acc))
            return 0;
        Vec *ma = vec_scale(acc, m);
        Vec *alf = NULL, *e = NULL;
        if (o->b && (!frame_alf(o->b, mech->N, &alf) || !euler_terms(o->b, &e)))
            return 0;
        for (int r = 0; r < nu; r++) {
            Ex *d;
            Vec *pa = vec_diff(acc, ud[r]);
            if (!vec_is_zero(pa)) {
                if (!vec_dot(ma, pa, &d))
                    return 0;
                vec_push(&Kt[r], d);
            }
            if (alf) {
                Vec *pw = vec_diff(alf, ud[r]);
                if (!vec_is_zero(pw)) {
                    if (!vec_dot(e, pw, &d))
                        return 0;
                    vec_push(&Kt[r], d);
                }
            }
        }
    }
    for (int i = 0; i < mech->forces.n; i++) {
        Force *f = mech->forces.v[i];
        if (vec_is_zero(f->F))
            continue;
        Vec *FF = vec_apply(f->F);
        for (int side = 0; side < 2; side++) {
            Point *at = side ? f->from : f->on;
            Vec *a;
            if (!at)
                continue;
            if (!point_acceleration(at, mech->N, &a))
                return 0;
            for (int r = 0; r < nu; r++) {
                Ex *d;
                if (!vec_dot(FF, vec_diff(a, ud[r]), &d))
                    return 0;
                vec_push(&Kt[r], side ? d : ex_neg(d));
            }
        }
    }
    for (int i = 0; i < mech->torques.n; i++) {
        Torque *t = mech->torques.v[i];
        if (vec_is_zero(t->T))
            continue;
        Vec *T = vec_apply(t->T);
        for (int side = 0; side < 2; side++) {
            Frame *on = side ? t->from : t->on;
            Vec *alf;
            if (!on)
                continue;
            if (!frame_alf(on, mech->N, &alf))
                return 0;
            for (int r = 0; r < nu; r++) {
                Ex *d;
                if (!vec_dot(T, vec_diff(alf, ud[r]), &d))
                    return 0;
                vec_push(&Kt[r], side ? d : ex_neg(d));
            }
        }
    }
    Ex **res = arena_alloc((size_t)nu * sizeof *res);
    for (int r = 0; r < nu; r++)
        res[r] = apply(ex_addv(Kt[r].n, (Ex **)Kt[r].v));
    *out = res;
    return 1;
}

/* ---- Lagrange's method ---- */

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
    KaneCtx kc = {nq, qd, Q};
    for (int i = 0; i < mech->forces.n; i++) {
        Force *f = mech->forces.v[i];
        if (vec_is_zero(f->F))
            continue;
        Vec *FF = vec_apply(f->F);
        if (!kane_force(f->on, FF, &kc))
            return 0;
        if (f->from && !kane_force(f->from, vec_scale(FF, ex_int(-1)), &kc))
            return 0;
    }
    for (int i = 0; i < mech->torques.n; i++) {
        Torque *t = mech->torques.v[i];
        if (vec_is_zero(t->T))
            continue;
        Vec *T = vec_apply(t->T);
        if (!kane_torque(t->on, T, &kc) || (t->from && !kane_torque(t->from, vec_scale(T, ex_int(-1)), &kc)))
            return 0;
    }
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
