/* eval/cmd_force.c - forces and torques (language.md 5): AddForce, AddForceSpring,
 * AddForceDamper (with a rate exponent), AddForceGravity, AddTorque, AddTorqueDamper, and the
 * value of each as the right side of an assignment. */
#include "cmd_force.h"

#include <math.h>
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

/* a force statement as the right side of an assignment (`F> = P.AddForceSpring(O, k)`) gives
 * the force it added, and the assignment prints it; written as a statement, it prints the
 * resultant it changed (language.md 5.1, 5.3) */
static int as_value(Eval *ev, Ast *call)
{
    return !(ev->cur && ev->cur->kind == ST_EXPR && ev->cur->rhs == call);
}

static Val *add_force_cmd(Eval *ev, Val *r, Ast *call, LowerCtx *lc)
{
    if (!force_receiver(r, call, lc))
        return NULL;
    if (r->kind == V_FRAME && !r->f->body) {
        diag_error(call->a->loc, "'%s' is a frame; apply a torque, or a force at one of its points", r->f->name);
        lc->failed = 1;
        return NULL;
    }
    Point *p = force_point(r), *o = NULL;
    if (call->nargs == 2) {
        Val *ov = ev_object_value(ev, call->args[0], lc);
        if (!ov)
            return NULL;
        if (ov->kind == V_POINT)
            o = ov->p;
        else if (ov->kind == V_FRAME && ov->f->body)
            o = ov->f->cm;
        else {
            diag_error(call->args[0]->loc, "'%s' is %s; a point is expected here", cmd_val_name(ov, call->args[0]), cmd_object_desc(ov));
            lc->failed = 1;
            return NULL;
        }
    }
    Vec *F = cmd_arg_vec(ev, call->args[call->nargs - 1], "AddForce", lc);
    if (!F)
        return NULL;
    dims_expect(call->args[call->nargs - 1]->loc, val_vector(F), NULL, dims_of(1, 1, -2), "AddForce", "a force", NULL);
    add_force(p, o, F);
    if (as_value(ev, call))
        return val_vector(F);
    cmd_respond_vec(ev, o ? arena_printf("Force_%s_%s>", p->name, o->name) : arena_printf("Force_%s>", p->name), point_force(p, o));
    return NULL;
}

/* n as a fraction p/q with q <= 1000, for the dimension of a damper's coefficient; 0: none */
static int small_fraction(double n, int *p, int *q)
{
    for (int d = 1; d <= 1000; d++) {
        double x = n * d, r = floor(x + 0.5);
        if (fabs(x - r) < 1e-9 * (fabs(x) + 1) && fabs(r) < 1e6) {
            *p = (int)r;
            *q = d;
            return 1;
        }
    }
    return 0;
}

/* The rate exponent n of a damper (the third argument of AddForceDamper, AddTorqueDamper): a
 * number, or a constant; positive.  *want becomes the dimension of the coefficient, base per
 * rate^n (language.md 5.1), when n is a number; where units are checked n must be one. */
static Ex *rate_exponent(Eval *ev, Ast *a, const char *cmd, UDim base, UDim rate, UDim *want, LowerCtx *lc)
{
    Ex *n = cmd_arg_scalar(ev, a, cmd, lc);
    if (!n)
        return NULL;
    dims_kind(a->loc, val_scalar(n), udim_none(), arena_printf("the exponent of %s", cmd));
    double x;
    int p, q;
    if (!ev_numeric(ev, n, &x, NULL)) {
        if (ev->opt->units != UNITS_OFF) {
            diag_error(a->loc, "the exponent of %s must be a numeric constant where units are checked", cmd);
            lc->failed = 1;
            return NULL;
        }
        return n;
    }
    if (!(x > 0)) {
        diag_error(a->loc, "the exponent of %s must be positive", cmd);
        lc->failed = 1;
        return NULL;
    }
    if (small_fraction(x, &p, &q))
        *want = udim_div(base, udim_pow(rate, p, q));
    return n;
}

/* a damper's coefficient (the second argument), with its dimension want (9.6:
 * `AddForceSpring expects a stiffness (kg/s^2) for 'k', not kg*m/s^2`) */
static Ex *coefficient(Eval *ev, Ast *call, Ast *ka, UDim want, const char *cmd, const char *desc, LowerCtx *lc)
{
    if (ka->kind == AST_UNIT)
        return cmd_unit_arg(ev, ka, want, cmd, desc, lc);
    Ex *k = cmd_arg_scalar(ev, ka, call->text, lc);
    if (k)
        dims_expect(ka->loc, val_scalar(k), NULL, want, cmd, desc, ast_source_text(ka->loc));
    return k;
}

static Val *spring_damper_cmd(Eval *ev, Val *r, Ast *call, int damper, LowerCtx *lc)
{
    if (!force_receiver(r, call, lc))
        return NULL;
    if (r->kind == V_FRAME && !r->f->body) {
        diag_error(call->a->loc, "'%s' is a frame; apply a torque, or a force at one of its points", r->f->name);
        lc->failed = 1;
        return NULL;
    }
    Point *p = force_point(r);
    Point *o = cmd_arg_point(ev, call->args[0], lc);
    const char *cmd = damper ? "AddForceDamper" : "AddForceSpring";
    const char *desc = damper ? "a damping coefficient" : "a stiffness";
    UDim want = damper ? dims_of(1, 0, -1) : dims_of(1, 0, -2);
    Ex *n = NULL;
    if (damper && call->nargs == 3 &&
        !(n = rate_exponent(ev, call->args[2], cmd, dims_of(1, 1, -2), dims_of(0, 1, -1), &want, lc)))
        return NULL;
    Ex *k = coefficient(ev, call, call->args[1], want, cmd, desc, lc);
    if (!o || !k)
        return NULL;
    Vec *F;
    if (damper) {
        Vec *vp, *vo;
        if (!point_velocity(p, mech->N, &vp) || !point_velocity(o, mech->N, &vo) || !damper_law(vec_sub(vp, vo), k, n, &F))
            return cmd_fail(call->name_loc, lc);
    } else {
        Vec *r2;
        if (!point_position(p, o, &r2))
            return cmd_fail(call->name_loc, lc);
        Ex *Ln = ex_zero;
        Ast *la = call->nargs == 3 ? call->args[2] : NULL;
        if (la && la->kind == AST_UNIT && !(Ln = cmd_unit_arg(ev, la, dims_of(0, 1, 0), cmd, "a length", lc)))
            return NULL;
        if (la && la->kind != AST_UNIT && !(Ln = cmd_arg_scalar(ev, la, call->text, lc)))
            return NULL;
        if (la && la->kind != AST_UNIT)
            dims_expect(call->args[2]->loc, val_scalar(Ln), NULL, dims_of(0, 1, 0), "AddForceSpring", "a length",
                        ast_source_text(call->args[2]->loc));
        if (ex_is_zero(Ln))
            F = vec_scale(r2, ex_neg(k));
        else {
            Ex *L;
            if (!vec_magnitude(r2, &L))
                return cmd_fail(call->name_loc, lc);
            F = vec_scale(r2, ex_neg(ex_div(ex_mul(k, ex_sub(L, Ln)), L)));
        }
    }
    if (damper)
        add_force_damper(p, o, F);
    else
        add_force_spring(p, o, F);
    if (as_value(ev, call))
        return val_vector(F);
    cmd_respond_vec(ev, arena_printf("Force_%s_%s>", p->name, o->name), point_force(p, o));
    return NULL;
}

/* B.AddTorqueDamper(A, c [, n]): -c*w_B_A> (or with the rate exponent n) on B from A, and so
 * its opposite on A (language.md 5.1) */
static Val *torque_damper_cmd(Eval *ev, Val *r, Ast *call, LowerCtx *lc)
{
    if (r->kind != V_FRAME) {
        diag_error(call->a->loc, "'%s' is %s; apply a force damper to it, or a torque damper to a frame or body",
                   cmd_val_name(r, call->a), cmd_object_desc(r));
        lc->failed = 1;
        return NULL;
    }
    const char *cmd = "AddTorqueDamper", *desc = "a torsional damping coefficient";
    Frame *a = cmd_arg_frame(ev, call->args[0], lc);
    UDim want = dims_of(1, 2, -1);
    Ex *n = NULL;
    if (call->nargs == 3 && !(n = rate_exponent(ev, call->args[2], cmd, dims_of(1, 2, -2), dims_of(0, 0, -1), &want, lc)))
        return NULL;
    Ex *c = coefficient(ev, call, call->args[1], want, cmd, desc, lc);
    if (!a || !c)
        return NULL;
    if (a == r->f) {
        diag_error(call->args[0]->loc, "%s needs two frames; '%s' does not turn in itself", cmd, a->name);
        lc->failed = 1;
        return NULL;
    }
    Vec *w, *T;
    if (!frame_w(r->f, a, &w) || !damper_law(w, c, n, &T))
        return cmd_fail(call->name_loc, lc);
    add_torque_damper(r->f, a, T);
    if (as_value(ev, call))
        return val_vector(T);
    cmd_respond_vec(ev, arena_printf("Torque_%s_%s>", r->f->name, a->name), frame_torque(r->f, a));
    return NULL;
}

static Val *gravity_cmd(Eval *ev, Val *r, Ast *call, LowerCtx *lc)
{
    Vec *g = cmd_arg_vec(ev, call->args[0], "AddForceGravity", lc);
    if (!g)
        return NULL;
    dims_expect(call->args[0]->loc, val_vector(g), NULL, dims_of(0, 1, -2), "AddForceGravity", "an acceleration", NULL);
    ObjSet one = {0}, *s = r->set;
    MObj o;
    if (r->kind == V_POINT || r->kind == V_FRAME) {
        if ((r->kind == V_POINT && !r->p->particle) || (r->kind == V_FRAME && !r->f->body)) {
            diag_error(call->a->loc, "'%s' is %s; it has no mass, so no gravity force", cmd_val_name(r, call->a), cmd_object_desc(r));
            lc->failed = 1;
            return NULL;
        }
        o = r->kind == V_POINT ? (MObj){r->p, NULL} : (MObj){NULL, r->f};
        one.n = 1;
        one.v = &o;
        s = &one;
    }
    int value = as_value(ev, call);
    Vec *sum = vec_zero();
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
            return NULL;
        }
        Point *at = x->p ? x->p : x->b->cm;
        Vec *F = vec_scale(g, m);
        add_force(at, NULL, F);
        sum = vec_add(sum, F);
        if (!value)
            cmd_respond_vec(ev, arena_printf("Force_%s>", at->name), point_force(at, NULL));
    }
    return value ? val_vector(sum) : NULL;      /* as a value: the forces it added, summed */
}

static Val *add_torque_cmd(Eval *ev, Val *r, Ast *call, LowerCtx *lc)
{
    if (r->kind != V_FRAME) {
        diag_error(call->a->loc, "'%s' is %s; apply a force to it, or a torque to a frame or body", cmd_val_name(r, call->a), cmd_object_desc(r));
        lc->failed = 1;
        return NULL;
    }
    Frame *a = NULL;
    if (call->nargs == 2 && !(a = cmd_arg_frame(ev, call->args[0], lc)))
        return NULL;
    Vec *T = cmd_arg_vec(ev, call->args[call->nargs - 1], "AddTorque", lc);
    if (!T)
        return NULL;
    dims_expect(call->args[call->nargs - 1]->loc, val_vector(T), NULL, dims_of(1, 2, -2), "AddTorque", "a torque", NULL);
    add_torque(r->f, a, T);
    if (as_value(ev, call))
        return val_vector(T);
    cmd_respond_vec(ev, a ? arena_printf("Torque_%s_%s>", r->f->name, a->name) : arena_printf("Torque_%s>", r->f->name),
                frame_torque(r->f, a));
    return NULL;
}


/* ---- the handlers of the rows (bound in cmd_table.c); as the right side of an assignment
 * each gives the force or torque it added ---- */

Val *cmd_add_force(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    (void)c;
    return add_force_cmd(ev, r, call, lc);
}

Val *cmd_spring_damper(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    return spring_damper_cmd(ev, r, call, c->variant, lc);
}

Val *cmd_gravity(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    (void)c;
    return gravity_cmd(ev, r, call, lc);
}

Val *cmd_add_torque(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    (void)c;
    return add_torque_cmd(ev, r, call, lc);
}

Val *cmd_torque_damper(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    (void)c;
    return torque_damper_cmd(ev, r, call, lc);
}
