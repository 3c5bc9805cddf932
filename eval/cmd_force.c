/* eval/cmd_force.c - forces and torques (language.md 5): AddForce, AddForceSpring,
 * AddForceDamper, AddForceGravity, AddTorque. */
#include "cmd_force.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* ---- forces ---- */

static Point *force_point(Val *r)
{
    return r->kind == V_POINT ? r->p : r->f->cm;
}

/* force_point needs a point or a frame: `k.AddForce(...)` on a scalar is an error, not a crash */
static int force_receiver(Val *r, Ast *call, LowerCtx *lc)
{
    if (r->kind == V_POINT || r->kind == V_FRAME)
        return 1;
    diag_error(call->a->loc, "'%s' is %s; %s needs a point, a particle or a rigid body", cmd_val_name(r, call->a),
               cmd_object_desc(r), call->text);
    lc->failed = 1;
    return 0;
}

static int add_force_cmd(Eval *ev, Val *r, Ast *call, LowerCtx *lc)
{
    if (!force_receiver(r, call, lc))
        return 0;
    if (r->kind == V_FRAME && !r->f->body) {
        diag_error(call->a->loc, "'%s' is a frame; apply a torque, or a force at one of its points", r->f->name);
        lc->failed = 1;
        return 0;
    }
    Point *p = force_point(r), *o = NULL;
    if (call->nargs == 2) {
        Val *ov = ev_object_value(ev, call->args[0], lc);
        if (!ov)
            return 0;
        if (ov->kind == V_POINT)
            o = ov->p;
        else if (ov->kind == V_FRAME && ov->f->body)
            o = ov->f->cm;
        else {
            diag_error(call->args[0]->loc, "'%s' is %s; a point is expected here", cmd_val_name(ov, call->args[0]), cmd_object_desc(ov));
            lc->failed = 1;
            return 0;
        }
    }
    Vec *F = cmd_arg_vec(ev, call->args[call->nargs - 1], "AddForce", lc);
    if (!F)
        return 0;
    dims_expect(call->args[call->nargs - 1]->loc, val_vector(F), NULL, dims_of(1, 1, -2), "AddForce", "a force", NULL);
    add_force(p, o, F);
    cmd_respond_vec(ev, o ? arena_printf("Force_%s_%s>", p->name, o->name) : arena_printf("Force_%s>", p->name), point_force(p, o));
    return 1;
}

static int spring_damper_cmd(Eval *ev, Val *r, Ast *call, int damper, LowerCtx *lc)
{
    if (!force_receiver(r, call, lc))
        return 0;
    if (r->kind == V_FRAME && !r->f->body) {
        diag_error(call->a->loc, "'%s' is a frame; apply a torque, or a force at one of its points", r->f->name);
        lc->failed = 1;
        return 0;
    }
    Point *p = force_point(r);
    Point *o = cmd_arg_point(ev, call->args[0], lc);
    /* language.md 9.6: `AddForceSpring expects a stiffness (kg/s^2) for 'k', not kg*m/s^2` */
    const char *cmd = damper ? "AddForceDamper" : "AddForceSpring";
    const char *desc = damper ? "a damping coefficient" : "a stiffness";
    UDim want = damper ? dims_of(1, 0, -1) : dims_of(1, 0, -2);
    Ast *ka = call->args[1];
    Ex *k = ka->kind == AST_UNIT ? cmd_unit_arg(ev, ka, want, cmd, desc, lc) : cmd_arg_scalar(ev, ka, call->text, lc);
    if (!o || !k)
        return 0;
    if (ka->kind != AST_UNIT)
        dims_expect(ka->loc, val_scalar(k), NULL, want, cmd, desc, ast_source_text(ka->loc));
    Vec *F;
    if (damper) {
        Vec *vp, *vo;
        if (!point_velocity(p, mech->N, &vp) || !point_velocity(o, mech->N, &vo))
            return cmd_fail(call->name_loc, lc) != NULL;
        F = vec_scale(vec_sub(vp, vo), ex_neg(k));
    } else {
        Vec *r2;
        if (!point_position(p, o, &r2))
            return cmd_fail(call->name_loc, lc) != NULL;
        Ex *Ln = ex_zero;
        Ast *la = call->nargs == 3 ? call->args[2] : NULL;
        if (la && la->kind == AST_UNIT && !(Ln = cmd_unit_arg(ev, la, dims_of(0, 1, 0), cmd, "a length", lc)))
            return 0;
        if (la && la->kind != AST_UNIT && !(Ln = cmd_arg_scalar(ev, la, call->text, lc)))
            return 0;
        if (la && la->kind != AST_UNIT)
            dims_expect(call->args[2]->loc, val_scalar(Ln), NULL, dims_of(0, 1, 0), "AddForceSpring", "a length",
                        ast_source_text(call->args[2]->loc));
        if (ex_is_zero(Ln))
            F = vec_scale(r2, ex_neg(k));
        else {
            Ex *L;
            if (!vec_magnitude(r2, &L))
                return cmd_fail(call->name_loc, lc) != NULL;
            F = vec_scale(r2, ex_neg(ex_div(ex_mul(k, ex_sub(L, Ln)), L)));
        }
    }
    add_force(p, o, F);
    cmd_respond_vec(ev, arena_printf("Force_%s_%s>", p->name, o->name), point_force(p, o));
    return 1;
}

static int gravity_cmd(Eval *ev, Val *r, Ast *call, LowerCtx *lc)
{
    Vec *g = cmd_arg_vec(ev, call->args[0], "AddForceGravity", lc);
    if (!g)
        return 0;
    dims_expect(call->args[0]->loc, val_vector(g), NULL, dims_of(0, 1, -2), "AddForceGravity", "an acceleration", NULL);
    ObjSet one = {0}, *s = r->set;
    MObj o;
    if (r->kind == V_POINT || r->kind == V_FRAME) {
        if ((r->kind == V_POINT && !r->p->particle) || (r->kind == V_FRAME && !r->f->body)) {
            diag_error(call->a->loc, "'%s' is %s; it has no mass, so no gravity force", cmd_val_name(r, call->a), cmd_object_desc(r));
            lc->failed = 1;
            return 0;
        }
        o = r->kind == V_POINT ? (MObj){r->p, NULL} : (MObj){NULL, r->f};
        one.n = 1;
        one.v = &o;
        s = &one;
    }
    for (int i = 0; i < s->n; i++) {
        MObj *x = &s->v[i];
        Ex *m = x->p ? x->p->mass : x->b->mass;
        const char *name = x->p ? x->p->name : x->b->name;
        if (!m) {
            int *reported = x->p ? &x->p->mass_failed : &x->b->mass_failed;
            if (!*reported)     /* reported once (docs/design.md, the recovery rule) */
                diag_error(call->name_loc, "'%s' has no mass; use %s.SetMass(...) first", name, name);
            *reported = 1;
            lc->failed = 1;
            return 0;
        }
        Point *at = x->p ? x->p : x->b->cm;
        add_force(at, NULL, vec_scale(g, m));
        cmd_respond_vec(ev, arena_printf("Force_%s>", at->name), point_force(at, NULL));
    }
    return 1;
}

static int add_torque_cmd(Eval *ev, Val *r, Ast *call, LowerCtx *lc)
{
    if (r->kind != V_FRAME) {
        diag_error(call->a->loc, "'%s' is %s; apply a force to it, or a torque to a frame or body", cmd_val_name(r, call->a), cmd_object_desc(r));
        lc->failed = 1;
        return 0;
    }
    Frame *a = NULL;
    if (call->nargs == 2 && !(a = cmd_arg_frame(ev, call->args[0], lc)))
        return 0;
    Vec *T = cmd_arg_vec(ev, call->args[call->nargs - 1], "AddTorque", lc);
    if (!T)
        return 0;
    dims_expect(call->args[call->nargs - 1]->loc, val_vector(T), NULL, dims_of(1, 2, -2), "AddTorque", "a torque", NULL);
    add_torque(r->f, a, T);
    cmd_respond_vec(ev, a ? arena_printf("Torque_%s_%s>", r->f->name, a->name) : arena_printf("Torque_%s>", r->f->name),
                frame_torque(r->f, a));
    return 1;
}


/* ---- the handlers of the rows (bound in cmd_table.c) ---- */

Val *cmd_add_force(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    (void)c;
    add_force_cmd(ev, r, call, lc);
    return NULL;
}

Val *cmd_spring_damper(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    spring_damper_cmd(ev, r, call, c->variant, lc);
    return NULL;
}

Val *cmd_gravity(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    (void)c;
    gravity_cmd(ev, r, call, lc);
    return NULL;
}

Val *cmd_add_torque(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    (void)c;
    add_torque_cmd(ev, r, call, lc);
    return NULL;
}
