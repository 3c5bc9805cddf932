/* eval/cmd_get.c - the getters (language.md 4, 7.8): of frames and points, and of
 * sets of particles and bodies. */
#include "cmd_get.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cmd_dyn.h"

/* System.GetKineticEnergy(), B.GetMass(), ...: of a set, a particle or a body; GetPower,
 * GetDynamics and the resultants also of a point (forces act on points too) */
Val *cmd_set_getter(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    const char *m = c->name;
    ObjSet *s;
    if ((c->recv & RV_POINT) && r->kind == V_POINT && !r->p->particle) {
        ObjSet *one = arena_alloc(sizeof *one);
        one->v = arena_alloc(sizeof *one->v);
        one->n = 1;
        one->v[0] = (MObj){r->p, NULL};
        s = one;
        if (c->variant == GET_DYNAMICS && !r->p->mass) {
            if (!r->p->mass_failed)
                diag_error(call->a->loc, "'%s' has no mass; use %s.SetMass(...) first", r->p->name, r->p->name);
            r->p->mass_failed = 1;      /* reported once */
            lc->failed = 1;
            return NULL;
        }
    } else if (!(s = cmd_as_set(r, call->a, c->what, lc)))
        return NULL;
    int ok = 0;
    Val *out = NULL;
    Ex *e;
    Vec *v;
    Point *o;
    switch (c->variant) {
    case GET_MASS:
        if ((ok = set_mass(s, &e)))
            out = val_scalar(e);
        break;
    case GET_KINETIC_ENERGY:
        if ((ok = set_kinetic_energy(s, &e)))
            out = val_scalar(e);
        break;
    case GET_LINEAR_MOMENTUM:
        if ((ok = set_linear_momentum(s, &v)))
            out = val_vector(v);
        break;
    case GET_ANGULAR_MOMENTUM: case GET_CM_POSITION: case GET_RESULTANT_MOMENT:
        if (!(o = cmd_arg_point(ev, call->args[0], lc)))
            return NULL;
        ok = c->variant == GET_ANGULAR_MOMENTUM ? set_angular_momentum(s, o, &v)
           : c->variant == GET_CM_POSITION ? set_cm_position(s, o, &v) : set_resultant_moment(s, o, &v);
        if (ok)
            out = val_vector(v);
        break;
    case GET_GRAVITY_POTENTIAL: {
        Vec *g = cmd_arg_vec(ev, call->args[0], m, lc);
        o = cmd_arg_point(ev, call->args[1], lc);
        if (!g || !o)
            return NULL;
        dims_expect(call->args[0]->loc, val_vector(g), NULL, dims_of(0, 1, -2), m, "an acceleration", NULL);
        if ((ok = set_gravity_potential(s, g, o, &e)))
            out = val_scalar(e);
        break;
    }
    case GET_POWER:
        if ((ok = set_power(s, &e)))
            out = val_scalar(e);
        break;
    case GET_RESULTANT_FORCE:
        if ((ok = set_resultant_force(s, &v)))
            out = val_vector(v);
        break;
    case GET_DYNAMICS:
        if (call->nargs == 1) {
            if (!(o = cmd_arg_point(ev, call->args[0], lc)))
                return NULL;
            ok = set_dynamics_moment(s, o, &v);
        } else
            ok = set_dynamics(s, &v);
        if (ok)
            out = val_vector(v);
        break;
    }
    if (lc->failed)
        return NULL;
    if (!ok)
        return cmd_fail(call->name_loc, lc);
    return out;
}

/* ---- frames ---- */

/* a getter's vector, or its magnitude (GetSpeed, GetAngularSpeed) */
static Val *vector_or_size(Vec *v, int size, Ast *a, LowerCtx *lc)
{
    if (!size)
        return val_vector(v);
    Ex *s;
    if (!vec_magnitude(v, &s))
        return cmd_fail(a->loc, lc);
    return val_scalar(s);
}

/* B.GetAngularVelocity(A), GetAngularAcceleration (variant 1), GetAngularSpeed (2) */
Val *cmd_frame_getter(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    Frame *f = cmd_arg_frame(ev, a->args[0], lc);
    Vec *v;
    if (!f)
        return NULL;
    int ok = c->variant == 1 ? frame_alf(r->f, f, &v) : frame_w(r->f, f, &v);
    return ok ? vector_or_size(v, c->variant == 2, a, lc) : cmd_fail(a->loc, lc);
}

Val *cmd_rotation_matrix(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)c;
    Frame *f = cmd_arg_frame(ev, a->args[0], lc);
    Ex *R[3][3];
    if (!f)
        return NULL;
    if (!frame_rotation(r->f, f, R))
        return cmd_fail(a->loc, lc);
    Val *mv = arena_alloc(sizeof *mv);
    mv->kind = V_MATRIX;
    mv->rows = mv->cols = 3;
    mv->el = arena_alloc(9 * sizeof *mv->el);
    for (int i = 0; i < 9; i++)
        mv->el[i] = val_scalar(R[i / 3][i % 3]);
    return mv;
}

/* the partials of v with respect to one speed, or to each generalized speed (an array) */
static Val *partials(Eval *ev, Vec *v, Ast *a, LowerCtx *lc)
{
    if (a->nargs == 2) {
        Ex *u = ev_lower(ev, a->args[1], lc);
        if (!u)
            return NULL;
        if (u->kind != EX_SYM) {
            diag_error(a->args[1]->loc, "%s expects a generalized speed", a->text);
            lc->failed = 1;
            return NULL;
        }
        return val_vector(vec_diff(v, u->u.sym));
    }
    /* one per independent generalized speed, in list order (7.8): the defaults of 1.6 too */
    PtrVec u = cmd_independent_speeds(ev);
    if (!u.n) {
        diag_error(a->name_loc, "no generalized speeds; use SetGeneralizedSpeed");
        lc->failed = 1;
        return NULL;
    }
    Val *arr = arena_alloc(sizeof *arr);
    arr->kind = V_ARRAY;
    arr->rows = u.n;
    arr->el = arena_alloc((size_t)(u.n + 1) * sizeof *arr->el);
    for (int i = 0; i < u.n; i++)
        arr->el[i] = val_vector(vec_diff(v, u.v[i]));
    return arr;
}

Val *cmd_partial_angular(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)c;
    Frame *f = cmd_arg_frame(ev, a->args[0], lc);
    Vec *w;
    if (!f)
        return NULL;
    if (!frame_w(r->f, f, &w))
        return cmd_fail(a->loc, lc);
    return partials(ev, w, a, lc);
}

/* ---- points ---- */

/* P.GetPosition(O), GetDistance (variant 1), GetDistanceSquared (2) */
Val *cmd_point_position(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    Point *o = cmd_arg_point(ev, a->args[0], lc);
    Vec *v;
    Ex *d;
    if (!o)
        return NULL;
    if (!point_position(r->p, o, &v))
        return cmd_fail(a->loc, lc);
    if (c->variant == 0)
        return val_vector(v);
    if (!vec_dot(v, v, &d))
        return cmd_fail(a->loc, lc);
    return val_scalar(c->variant == 1 ? ex_pow(d, ex_rat(1, 2)) : d);
}

/* P.GetVelocity(N), GetAcceleration (variant 1), GetSpeed (2) */
Val *cmd_point_velocity(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    Frame *f = cmd_arg_frame(ev, a->args[0], lc);
    Vec *v;
    if (!f)
        return NULL;
    int ok = c->variant == 1 ? point_acceleration(r->p, f, &v) : point_velocity(r->p, f, &v);
    return ok ? vector_or_size(v, c->variant == 2, a, lc) : cmd_fail(a->loc, lc);
}

Val *cmd_partial_velocity(Eval *ev, Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    (void)c;
    Frame *f = cmd_arg_frame(ev, a->args[0], lc);
    Vec *v;
    if (!f)
        return NULL;
    if (!point_velocity(r->p, f, &v))
        return cmd_fail(a->loc, lc);
    return partials(ev, v, a, lc);
}
