/* mech/point.c - the kinematics of points: position from another point, velocity and
 * acceleration in a frame (language.md 4), from the script's Translate and SetVelocity or from
 * the frames the points are fixed in. */
#include "mech.h"

static int fixed_in_newtonian(Point *p)
{
    return p->fixed_in && p->fixed_in->newtonian;
}

Frame *frame_weld_root(Frame *f)
{
    int guard = 0;
    while (f && f->fixed_in && guard++ < 100000)
        f = f->fixed_in;
    return f;
}

Frame *point_welded(Point *p, Point *o)
{
    if (!p->fixed_in || !o->fixed_in || frame_weld_root(p->fixed_in) != frame_weld_root(o->fixed_in))
        return NULL;
    return frame_weld_root(p->fixed_in);
}

/* v_P_N> = v_O_N> + Cross(w_B_N>, r>) for P welded to B, else v_O_N> + Dt(r>, N) (language.md 4.2) */
int point_link_velocity(Point *p, Vec **out)
{
    Frame *N = mech->N;
    Vec *vo, *d, *r = vec_apply(p->pos);
    if (!point_velocity(p->from, N, &vo))
        return 0;
    if (p->weld) {
        Vec *w;
        if (!frame_w(p->weld, N, &w) || !vec_cross(w, r, &d))
            return 0;
    } else if (!vec_dt(r, N, &d))
        return 0;
    *out = vec_apply(vec_add(vo, d));
    return 1;
}

/* a_P_N> = a_O_N> + Cross(alf_B_N>, r>) + Cross(w_B_N>, Cross(w_B_N>, r>)) for P welded to B, else
 * a_O_N> + the second derivative of r> in N, the velocity's parts kept (4.1) */
int point_link_acceleration(Point *p, Vec **out)
{
    Frame *N = mech->N;
    Vec *ao, *d, *r = vec_apply(p->pos);
    if (!point_acceleration(p->from, N, &ao))
        return 0;
    if (p->weld) {
        Vec *w, *alf, *c1, *wr, *c2;
        if (!frame_w(p->weld, N, &w) || !frame_alf(p->weld, N, &alf) || !vec_cross(alf, r, &c1) || !vec_cross(w, r, &wr) ||
            !vec_cross(w, wr, &c2))
            return 0;
        d = vec_add(c1, c2);
    } else {
        Vec *d1;
        if (!vec_dt(r, N, &d1) || !vec_dt(d1, N, &d))
            return 0;
    }
    *out = vec_apply(vec_add(ao, d));
    return 1;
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
        if (!point_link_velocity(p, out))
            return 0;
        p->vc = *out;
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
        if (!point_link_acceleration(p, out))
            return 0;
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
