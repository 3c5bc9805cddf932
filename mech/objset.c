/* mech/objset.c - sets of particles and bodies (ObjSet: System, or the objects a command
 * names) and their quantities (language.md 7.8): mass, kinetic energy, momenta, mass centre,
 * gravity's potential energy, power, the resultants of the applied forces and torques (of all,
 * of those from one object, of the torques alone), GetDynamics and GetStatics.  A set may also
 * hold frames without mass (RigidFrame) and points without mass, for the resultants,
 * GetDynamics and GetStatics: what acts on them counts, they add no inertia. */
#include "objset.h"

static Ex *apply(Ex *e) { return mech->apply ? mech->apply(e, mech->apply_ctx) : e; }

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

int obj_mass(MObj *o, Ex **m)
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

Point *obj_point(MObj *o) { return o->p ? o->p : o->b->cm; }

int obj_inertia(MObj *o, Dyad **I)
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
    for (int i = 0; i < mech->forces.all.n; i++) {
        Force *f = mech->forces.all.v[i];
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
    for (int i = 0; i < mech->torques.all.n; i++) {
        Torque *t = mech->torques.all.v[i];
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
static int skip_force(Point *at, Vec *F, void *ctx)
{
    (void)at;
    (void)F;
    (void)ctx;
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
    /* an action and reaction pair between two objects of the set: its forces cancel, its moments
     * only when the force is along the line between its points (a spring): otherwise (a damper,
     * -b*(v_P_N> - v_O_N>), or a pair force of any direction) it adds Cross(p_O_P>, F>) */
    for (int i = 0; i < mech->forces.all.n; i++) {
        Force *f = mech->forces.all.v[i];
        if (vec_is_zero(f->F) || !f->from || !holds_point(s, f->on) || !holds_point(s, f->from))
            continue;
        Vec *F = vec_sub(f->F, f->Fs), *r, *c;     /* a spring's moments cancel: left out */
        if (vec_is_zero(F))
            continue;
        if (!point_position(f->on, f->from, &r) || !vec_cross(r, vec_apply(F), &c))
            return 0;
        if (!vec_is_zero(c))
            a.v = vec_add(a.v, c);
    }
    *out = a.v;
    return 1;
}

int set_resultant_torque(ObjSet *s, Vec **out)
{
    Acc a = {vec_zero(), NULL, NULL, NULL};
    if (!each_force(s, 1, skip_force, moment_torque, &a))
        return 0;
    *out = a.v;
    return 1;
}

/* the forces (torques) on the objects of q from those of p: each record from p on q, less
 * each record from q on p (its reaction) */
int set_pair_force(ObjSet *q, ObjSet *p, Vec **out)
{
    Vec *F = vec_zero();
    for (int i = 0; i < mech->forces.all.n; i++) {
        Force *f = mech->forces.all.v[i];
        if (vec_is_zero(f->F) || !f->from)
            continue;
        if (holds_point(q, f->on) && holds_point(p, f->from))
            F = vec_add(F, vec_apply(f->F));
        else if (holds_point(p, f->on) && holds_point(q, f->from))
            F = vec_sub(F, vec_apply(f->F));
    }
    *out = F;
    return 1;
}

int set_pair_torque(ObjSet *q, ObjSet *p, Vec **out)
{
    Vec *T = vec_zero();
    for (int i = 0; i < mech->torques.all.n; i++) {
        Torque *t = mech->torques.all.v[i];
        if (vec_is_zero(t->T) || !t->from)
            continue;
        if (holds_frame(q, t->on) && holds_frame(p, t->from))
            T = vec_add(T, vec_apply(t->T));
        else if (holds_frame(p, t->on) && holds_frame(q, t->from))
            T = vec_sub(T, vec_apply(t->T));
    }
    *out = T;
    return 1;
}

/* GetStatics: GetDynamics without the inertia terms, minus the resultant force (o NULL) or
 * minus the resultant moment about o (7.1) */
int set_statics(ObjSet *s, Point *o, Vec **out)
{
    Vec *R;
    if (!(o ? set_resultant_moment(s, o, &R) : set_resultant_force(s, &R)))
        return 0;
    *out = vec_scale(R, ex_int(-1));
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

/* a frame with no mass (a RigidFrame) in a set: only what acts on it counts (language.md 7.1) */
static int massless_frame(MObj *o) { return o->b && !o->b->body; }

int set_dynamics(ObjSet *s, Vec **out)
{
    Vec *D = vec_zero();
    for (int i = 0; i < s->n; i++) {
        if (massless_frame(&s->v[i]))
            continue;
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

int obj_euler(Frame *b, Vec **out)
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
        if (massless_frame(ob))
            continue;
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
            if (!obj_euler(ob->b, &e))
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
