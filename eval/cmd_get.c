/* eval/cmd_get.c - the getters (language.md 4, 5.1, 7.1, 7.8): of frames and points, of sets
 * of particles and bodies, the resultants of the forces and torques, GetStatics, and the
 * potential energy of a spring. */
#include "cmd_get.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "cmd_dyn.h"

/* a set of one object, which may have no mass (a point, a frame) */
static ObjSet *set_of_one(MObj o)
{
    ObjSet *one = arena_alloc(sizeof *one);
    one->v = arena_alloc(sizeof *one->v);
    one->n = 1;
    one->v[0] = o;
    return one;
}

/* the object an argument names, as a set: the forces (torques) from it (Q.GetResultantForce(P),
 * B.GetResultantTorque(A)); torques: a frame or body, else a point, particle or body */
static ObjSet *arg_object(Eval *ev, Ast *a, int torques, LowerCtx *lc)
{
    if (torques) {
        Frame *f = cmd_arg_frame(ev, a, lc);
        return f ? set_of_one((MObj){NULL, f}) : NULL;
    }
    Val *v = ev_object_value(ev, a, lc);
    if (!v)
        return NULL;
    if (v->kind == V_POINT)
        return set_of_one((MObj){v->p, NULL});
    if (v->kind == V_FRAME)
        return set_of_one((MObj){NULL, v->f});
    diag_error(a->loc, "'%s' is %s; a point, a particle, a frame or a body is expected here", cmd_val_name(v, a), cmd_object_desc(v));
    lc->failed = 1;
    return NULL;
}

/* System.GetKineticEnergy(), B.GetMass(), ...: of a set, a particle or a body; GetPower,
 * GetDynamics, GetStatics and the resultants also of a point (forces act on points too), and
 * the last three of a frame without mass (what acts on it, 7.1) */
Val *cmd_set_getter(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    const char *m = c->name;
    ObjSet *s;
    if ((c->recv & RV_POINT) && r->kind == V_POINT && !r->p->particle) {
        s = set_of_one((MObj){r->p, NULL});
        if (c->variant == GET_DYNAMICS && !r->p->mass) {
            if (!r->p->mass_failed)
                diag_error(call->a->loc, "'%s' has no mass; use %s.SetMass(...) first", r->p->name, r->p->name);
            r->p->mass_failed = 1;      /* reported once */
            lc->failed = 1;
            return NULL;
        }
    } else if ((c->recv & RV_FRAME) && r->kind == V_FRAME && !r->f->body)
        s = set_of_one((MObj){NULL, r->f});
    else if (!(s = cmd_as_set(r, call->a, c->what, lc)))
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
    case GET_RESULTANT_FORCE: case GET_RESULTANT_TORQUE: {
        int torques = c->variant == GET_RESULTANT_TORQUE;
        if (call->nargs == 1) {         /* Q.GetResultantForce(P): the forces on Q from P (5.1) */
            ObjSet *from = arg_object(ev, call->args[0], torques, lc);
            if (!from)
                return NULL;
            ok = torques ? set_pair_torque(s, from, &v) : set_pair_force(s, from, &v);
        } else
            ok = torques ? set_resultant_torque(s, &v) : set_resultant_force(s, &v);
        if (ok)
            out = val_vector(v);
        break;
    }
    case GET_STATICS:
        o = NULL;
        if (call->nargs == 1 && !(o = cmd_arg_point(ev, call->args[0], lc)))
            return NULL;
        if ((ok = set_statics(s, o, &v)))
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

/* Q.GetForceSpringPotentialEnergy(O, k [, Ln]): k/2*(|p_O_Q>| - Ln)^2, k/2*Dot(p_O_Q>, p_O_Q>)
 * when Ln is left out or 0 (5.1); it adds no force.  For a body, of its mass centre, as
 * AddForceSpring. */
Val *cmd_spring_potential(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    Point *q = r->kind == V_POINT ? r->p : r->f->cm;
    Point *o = cmd_arg_point(ev, call->args[0], lc);
    const char *cmd = c->name;
    Ast *ka = call->args[1], *la = call->nargs == 3 ? call->args[2] : NULL;
    Ex *k = ka->kind == AST_UNIT ? cmd_unit_arg(ev, ka, dims_of(1, 0, -2), cmd, "a stiffness", lc)
                                 : cmd_arg_scalar(ev, ka, call->text, lc);
    if (k && ka->kind != AST_UNIT)
        dims_expect(ka->loc, val_scalar(k), NULL, dims_of(1, 0, -2), cmd, "a stiffness", ast_source_text(ka->loc));
    Ex *Ln = ex_zero;
    if (la) {
        Ln = la->kind == AST_UNIT ? cmd_unit_arg(ev, la, dims_of(0, 1, 0), cmd, "a length", lc)
                                  : cmd_arg_scalar(ev, la, call->text, lc);
        if (Ln && la->kind != AST_UNIT)
            dims_expect(la->loc, val_scalar(Ln), NULL, dims_of(0, 1, 0), cmd, "a length", ast_source_text(la->loc));
    }
    if (!o || !k || !Ln)
        return NULL;
    Vec *p;
    Ex *pp, *L;
    if (!point_position(q, o, &p) || !vec_dot(p, p, &pp))
        return cmd_fail(call->name_loc, lc);
    if (ex_is_zero(Ln))
        return val_scalar(ex_mul(ex_rat(1, 2), ex_mul(k, pp)));
    if (!vec_magnitude(p, &L))
        return cmd_fail(call->name_loc, lc);
    return val_scalar(ex_mul(ex_rat(1, 2), ex_mul(k, ex_powi(ex_sub(L, Ln), 2))));
}
