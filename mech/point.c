/* mech/point.c - the kinematics of points: position from another point, velocity and
 * acceleration in a frame (language.md 4), from the script's Translate and SetVelocity or from
 * the frames the points are fixed in. */
#include "mech.h"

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
