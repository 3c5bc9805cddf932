/* eval/cmd.c - the table of commands and their dispatch: ev_method, ev_mech_call,
 * ev_lower_call; the helpers shared by the command families (cmd.h). */
#include "cmd.h"

#include <stdio.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>


/* case-insensitive strstr */
int cmd_has_word(const char *s, const char *w)
{
    size_t n = strlen(w);
    for (; *s; s++)
        if (strncasecmp(s, w, n) == 0)
            return 1;
    return 0;
}

static Ex *apply_cb(Ex *e, void *ctx) { return ev_apply_defs(ctx, e); }
Ex *cmd_explicit_cb(Ex *e, void *ctx)
{
    (void)ctx;
    return ex_explicit(e);
}

int cmd_ensure_mech(Eval *ev)
{
    if (!mech)
        mech_init(apply_cb, ev);
    return 1;
}

Val *cmd_fail(Loc loc, LowerCtx *lc)
{
    if (!mech->err_silent) {
        diag_error(loc, "%s", mech->err);
        mech_err_reported();
    }
    lc->failed = 1;
    return NULL;
}

int cmd_need_N(Loc loc, LowerCtx *lc)
{
    if (!mech || !mech->N) {
        diag_error(loc, "no NewtonianFrame has been declared");
        lc->failed = 1;
        return 0;
    }
    return 1;
}

/* ---- arguments ---- */

const char *cmd_object_desc(Val *v)
{
    if (v->kind == V_FRAME)
        return v->f->body ? "a rigid body" : "a frame";
    if (v->kind == V_POINT)
        return v->p->particle ? "a particle" : "a point";
    if (v->ent && v->kind == V_SCALAR)     /* a quantity's name where an object is meant (0.2) */
        switch (v->ent->kind) {
        case E_CONST: return "a constant";
        case E_VAR: return "a variable";
        case E_SPEC: return "a specified";
        case E_NAME: case E_FAILED: case E_FRAME: case E_POINT: case E_ARRAY: case E_VEC: case E_DYAD: break;
        }
    return val_kind_name(v->kind);
}

const char *cmd_val_name(Val *v, Ast *a)
{
    if (v->kind == V_FRAME)
        return v->f->name;
    if (v->kind == V_POINT)
        return v->p->name;
    if (v->ent)
        return v->ent->name;
    return ast_source_text(a->loc);
}

Val *cmd_arg(Eval *ev, Ast *a, LowerCtx *lc)
{
    return ev_value(ev, a, lc);
}

/* an argument of the given kind; cmd names the command in the message for a scalar or a
 * vector of the wrong kind, objects are named by what they are */
Val *cmd_arg_of(Eval *ev, Ast *a, VKind want, const char *cmd, LowerCtx *lc)
{
    Val *v = want == V_FRAME || want == V_POINT ? ev_object_value(ev, a, lc) : cmd_arg(ev, a, lc);
    if (!v || v->kind == want)
        return v;
    if (want == V_FRAME || want == V_POINT)
        diag_error(a->loc, "'%s' is %s; a %s is expected here", cmd_val_name(v, a), cmd_object_desc(v),
                   want == V_FRAME ? "frame" : "point");
    else
        diag_error(a->loc, "%s expects %s, got %s", cmd, val_kind_name(want), val_kind_name(v->kind));
    lc->failed = 1;
    return NULL;
}

Vec *cmd_arg_vec(Eval *ev, Ast *a, const char *cmd, LowerCtx *lc)
{
    Val *v = cmd_arg_of(ev, a, V_VECTOR, cmd, lc);
    return v ? v->v : NULL;
}

Ex *cmd_arg_scalar(Eval *ev, Ast *a, const char *cmd, LowerCtx *lc)
{
    Val *v = cmd_arg_of(ev, a, V_SCALAR, cmd, lc);
    return v ? v->s : NULL;
}

/* `800 N/m`, `1 kg*m^2` as a command argument: the SI value of the number; its unit is
 * checked against want at once (language.md 9.6), the value itself is a plain number */
Ex *cmd_unit_arg(Eval *ev, Ast *a, UDim want, const char *cmd, const char *desc, LowerCtx *lc)
{
    Ex *v = ev_lower(ev, a->a, lc);
    if (!v)
        return NULL;
    double x;
    if (!ev_literal(v) || !ev_numeric(ev, v, &x, NULL)) {
        diag_error(a->unit->loc, "a unit may only follow a numeric value");
        lc->failed = 1;
        return NULL;
    }
    UnitValue u;
    if (!ev_unit(ev, a->unit, &u)) {
        lc->failed = 1;
        return NULL;
    }
    dims_expect(a->loc, NULL, &u.dim, want, cmd, desc, NULL);
    return u.factor == 1 ? v : ex_float(x * u.factor, NULL);
}

Frame *cmd_arg_frame(Eval *ev, Ast *a, LowerCtx *lc)
{
    Val *v = cmd_arg_of(ev, a, V_FRAME, NULL, lc);
    return v ? v->f : NULL;
}

Point *cmd_arg_point(Eval *ev, Ast *a, LowerCtx *lc)
{
    Val *v = cmd_arg_of(ev, a, V_POINT, NULL, lc);
    return v ? v->p : NULL;
}

int cmd_nargs(Ast *call, int lo, int hi, const char *usage, LowerCtx *lc)
{
    if (call->nargs >= lo && call->nargs <= hi)
        return 1;
    diag_error(call->name_loc, "%s expects %s", call->text, usage);
    lc->failed = 1;
    return 0;
}

void cmd_respond_vec(Eval *ev, const char *name, Vec *v)
{
    if (ev->want_tr)
        tr_response(ev, name, vec_to_text(v));
}

void cmd_respond_ex(Eval *ev, const char *name, Ex *e)
{
    if (ev->want_tr)
        tr_response(ev, name, ex_to_text(e));
}



Val *cmd_array_of(int n, Ex **x)
{
    Val *v = arena_alloc(sizeof *v);
    v->kind = V_ARRAY;
    v->rows = n;
    v->el = arena_alloc((size_t)(n + 1) * sizeof *v->el);
    for (int i = 0; i < n; i++)
        v->el[i] = val_scalar(x[i]);
    return v;
}

/* ---- the table ---- */

enum { MANY = INT_MAX };

#define METHOD(name, recv, lo, hi, usage, fn, variant, flags) {name, CMD_METHOD, recv, lo, hi, usage, fn, NULL, variant, flags, NULL, NULL}
#define METHOD_WHY(name, recv, lo, hi, usage, fn, variant, flags, why) {name, CMD_METHOD, recv, lo, hi, usage, fn, NULL, variant, flags, NULL, why}
#define GETTER(name, recv, lo, hi, usage, what, why) {name, CMD_METHOD, recv, lo, hi, usage, cmd_set_getter, NULL, 0, 0, what, why}
#define FUNC(name, lo, hi, usage, fn, variant, flags) {name, CMD_FUNC, 0, lo, hi, usage, fn, NULL, variant, flags, NULL, NULL}
#define SCALAR(name, lo, hi, fn, flags) {name, CMD_SCALAR, 0, lo, hi, NULL, NULL, fn, 0, flags, NULL, NULL}
#define ROTATIONS(prefix, fn)                                                                              \
    METHOD(prefix "X", RV_FRAMES, 2, 2, "a frame and an angle", fn, 0, 0),                                 \
    METHOD(prefix "Y", RV_FRAMES, 2, 2, "a frame and an angle", fn, 0, 0),                                 \
    METHOD(prefix "Z", RV_FRAMES, 2, 2, "a frame and an angle", fn, 0, 0),                                 \
    METHOD(prefix "PositiveX", RV_FRAMES, 2, 2, "a frame and an angle", fn, 0, 0),                         \
    METHOD(prefix "PositiveY", RV_FRAMES, 2, 2, "a frame and an angle", fn, 0, 0),                         \
    METHOD(prefix "PositiveZ", RV_FRAMES, 2, 2, "a frame and an angle", fn, 0, 0),                         \
    METHOD(prefix "NegativeX", RV_FRAMES, 2, 2, "a frame and an angle", fn, 0, 0),                         \
    METHOD(prefix "NegativeY", RV_FRAMES, 2, 2, "a frame and an angle", fn, 0, 0),                         \
    METHOD(prefix "NegativeZ", RV_FRAMES, 2, 2, "a frame and an angle", fn, 0, 0),                         \
    METHOD(prefix, RV_FRAMES, 3, MANY, "a frame, a rotation sequence and its angles", fn, 0, 0)

static const char SEQ[] = "a frame, a rotation sequence and its angles";

const Cmd cmd_table[] = {
    /* kinematics (cmd_kin.c) */
    ROTATIONS("Rotate", cmd_rotate),
    ROTATIONS("SetRotationMatrix", cmd_rotate),
    METHOD("SetRotationMatrixODE", RV_FRAMES, 3, MANY, SEQ, cmd_rotation_ode, 0, 0),
    METHOD("SetAngularVelocity", RV_FRAMES, 2, 2, "a frame and a vector", cmd_angular, 0, 0),
    METHOD("SetAngularAcceleration", RV_FRAMES, 2, 2, "a frame and a vector", cmd_angular, 0, 0),
    METHOD("SetAngularVelocityAcceleration", RV_FRAMES, 2, 2, "a frame and a vector", cmd_angular, 0, 0),
    METHOD("Translate", RV_POINTS, 2, 2, "a point and a position vector", cmd_translate, 0, 0),
    METHOD("SetPosition", RV_POINTS, 2, 2, "a point and a position vector", cmd_translate, 0, 0),
    METHOD("SetPositionVelocity", RV_POINTS, 2, 2, "a point and a position vector", cmd_translate, 0, 0),
    METHOD("SetVelocity", RV_POINTS, 2, 3, "a frame and a vector (or a point)", cmd_set_velocity, 0, 0),
    METHOD("SetAcceleration", RV_POINTS, 2, 3, "a frame and a vector (or a point)", cmd_set_velocity, 0, 0),
    METHOD("SetVelocityAcceleration", RV_POINTS, 2, 3, "a frame and a vector (or a point)", cmd_set_velocity, 0, 0),
    /* mass and inertia (cmd_mass.c) */
    METHOD_WHY("SetMass", RV_PARTICLE | RV_BODY, 1, 1, "one mass", cmd_set_mass, 0, CMD_NO_N, "%s needs a particle or a rigid body"),
    METHOD_WHY("SetInertia", RV_BODY, -1, 0, NULL, cmd_set_inertia, 0, CMD_NO_N, "%s needs a rigid body"),
    METHOD_WHY("SetMassInertia", RV_BODY, -1, 0, NULL, cmd_set_inertia, 1, CMD_NO_N, "%s needs a rigid body"),
    /* forces (cmd_force.c) */
    METHOD("AddForce", RV_POINTS | RV_BODY, 1, 2, "a force vector, or a point and a force vector", cmd_add_force, 0, CMD_OWN_RECV),
    METHOD("AddForceSpring", RV_POINTS | RV_BODY, 2, 3, "a point, a stiffness and an optional natural length", cmd_spring_damper, 0,
           CMD_OWN_RECV),
    METHOD("AddForceDamper", RV_POINTS | RV_BODY, 2, 2, "a point and a damping constant", cmd_spring_damper, 1, CMD_OWN_RECV),
    METHOD_WHY("AddForceGravity", RV_MASSES, 1, 1, "a gravitational acceleration vector", cmd_gravity, 0, 0,
               "it has no mass, so no gravity force"),
    METHOD_WHY("AddTorque", RV_FRAMES, 1, 2, "a torque vector, or a frame and a torque vector", cmd_add_torque, 0, 0,
               "apply a force to it, or a torque to a frame or body"),
    /* getters (cmd_get.c) */
    METHOD("GetAngularVelocity", RV_FRAMES, 1, 1, "a frame", cmd_frame_getter, 0, 0),
    METHOD("GetAngularAcceleration", RV_FRAMES, 1, 1, "a frame", cmd_frame_getter, 1, 0),
    METHOD("GetAngularSpeed", RV_FRAMES, 1, 1, "a frame", cmd_frame_getter, 2, 0),
    METHOD("GetRotationMatrix", RV_FRAMES, 1, 1, "a frame", cmd_rotation_matrix, 0, 0),
    METHOD("GetPartialAngularVelocity", RV_FRAMES, 1, 2, "a frame and a speed", cmd_partial_angular, 0, 0),
    METHOD("GetPosition", RV_POINTS, 1, 1, "a point", cmd_point_position, 0, 0),
    METHOD("GetDistance", RV_POINTS, 1, 1, "a point", cmd_point_position, 1, 0),
    METHOD("GetDistanceSquared", RV_POINTS, 1, 1, "a point", cmd_point_position, 2, 0),
    METHOD("GetVelocity", RV_POINTS, 1, 1, "a frame", cmd_point_velocity, 0, 0),
    METHOD("GetAcceleration", RV_POINTS, 1, 1, "a frame", cmd_point_velocity, 1, 0),
    METHOD("GetSpeed", RV_POINTS, 1, 1, "a frame", cmd_point_velocity, 2, 0),
    METHOD("GetPartialVelocity", RV_POINTS, 1, 2, "a frame and a speed", cmd_partial_velocity, 0, 0),
    GETTER("GetMass", RV_MASSES, 0, 0, "no arguments", NULL, "it has no mass"),
    GETTER("GetKineticEnergy", RV_MASSES, 0, 0, "no arguments", "kinetic energy", "it has no mass, so no " "kinetic energy"),
    GETTER("GetLinearMomentum", RV_MASSES, 0, 0, "no arguments", "linear momentum", "it has no mass, so no " "linear momentum"),
    GETTER("GetAngularMomentum", RV_MASSES, 1, 1, "a point", "angular momentum", "it has no mass, so no " "angular momentum"),
    GETTER("GetCmPosition", RV_MASSES, 1, 1, "a point", "mass centre", "it has no mass, so no " "mass centre"),
    GETTER("GetForceGravityPotentialEnergy", RV_MASSES, 2, 2, "a gravity vector and a point", "gravity potential energy", "it has no mass, so no " "gravity potential energy"),
    GETTER("GetPower", RV_MASSES | RV_POINT, 0, 0, "no arguments", NULL, "it has no mass"),
    GETTER("GetDynamics", RV_MASSES | RV_POINT, 0, 1, "no arguments, or a point", NULL, "it has no mass"),
    GETTER("GetResultantForce", RV_MASSES | RV_POINT, 0, 0, "no arguments", NULL, "it has no mass"),
    GETTER("GetResultantMoment", RV_MASSES | RV_POINT, 1, 1, "a point", NULL, "it has no mass"),
    /* dynamics (cmd_dyn.c) */
    METHOD("GetDynamicsKane", RV_SYSTEM, 0, 0, "no arguments", cmd_kane, 0, CMD_OWN_RECV),
    METHOD("GetKaneDynamics", RV_SYSTEM, 0, 0, "no arguments", cmd_kane, 0, CMD_OWN_RECV),
    METHOD("GetDynamicsLagrange", RV_SYSTEM, 0, 1, "no arguments, or the potential energy (SystemPotential = U)", cmd_lagrange, 0,
           CMD_OWN_RECV),
    FUNC("GetDynamicsLagrange", 0, 1, "no arguments, or the potential energy (SystemPotential = U)", cmd_lagrange, 0, 0),
    FUNC("SetGeneralizedSpeed", -1, 0, NULL, cmd_gen_speeds, 0, CMD_NO_N),
    FUNC("SetGeneralizedSpeeds", -1, 0, NULL, cmd_gen_speeds, 0, CMD_NO_N),
    FUNC("SetGeneralizedCoordinate", -1, 0, NULL, cmd_gen_coords, 0, CMD_NO_N),
    FUNC("SetGeneralizedCoordinates", -1, 0, NULL, cmd_gen_coords, 0, CMD_NO_N),
    /* functions (cmd_fn.c); a FUNC with CMD_COUNT_SELECTS is this entry only for that many arguments */
    FUNC("System", 1, MANY, NULL, cmd_system, 0, CMD_COUNT_SELECTS),
    FUNC("Dot", 2, 2, "2 arguments", cmd_dot_cross, 0, CMD_NO_N),
    FUNC("Cross", 2, 2, "2 arguments", cmd_dot_cross, 1, CMD_NO_N),
    FUNC("Express", 2, 2, "a vector or dyadic and a frame", cmd_express, 0, CMD_NO_N),
    FUNC("GetMagnitude", 1, 1, "one vector", cmd_magnitude, 0, CMD_NO_N),
    FUNC("GetMagnitudeSquared", 1, 1, "one vector", cmd_magnitude, 1, CMD_NO_N),
    FUNC("GetUnitVector", 1, 1, "one vector", cmd_magnitude, 2, CMD_NO_N),
    FUNC("GetAngleBetweenVectors", 2, 2, "2 vectors", cmd_angle_between, 0, CMD_NO_N),
    FUNC("GetAngleBetweenUnitVectors", 2, 2, "2 vectors", cmd_angle_between, 1, CMD_NO_N),
    FUNC("Dt", 1, MANY, NULL, cmd_dt_vec, 0, CMD_NO_N | CMD_COUNT_SELECTS),
    FUNC("D", 2, 2, NULL, cmd_d_vec, 0, CMD_NO_N | CMD_COUNT_SELECTS),
    FUNC("Explicit", 1, MANY, NULL, cmd_explicit_val, 0, CMD_NO_N | CMD_COUNT_SELECTS),
    FUNC("Expand", 1, MANY, NULL, cmd_each, 0, CMD_NO_N | CMD_COUNT_SELECTS),
    FUNC("Factor", 1, MANY, NULL, cmd_each, 0, CMD_NO_N | CMD_COUNT_SELECTS),
    FUNC("FactorQuadratic", 1, MANY, NULL, cmd_each, 0, CMD_NO_N | CMD_COUNT_SELECTS),
    FUNC("Evaluate", 1, MANY, NULL, cmd_each, 0, CMD_NO_N | CMD_COUNT_SELECTS),
    FUNC("EvaluateToNumber", 1, MANY, NULL, cmd_each, 0, CMD_NO_N | CMD_COUNT_SELECTS),
    FUNC("EvaluateAtInput", 1, MANY, NULL, cmd_each, 0, CMD_NO_N | CMD_COUNT_SELECTS),
    /* symbolic commands of scalars (cmd_fn.c, called by ev_lower_call) */
    SCALAR("Evaluate", 1, MANY, cmd_evaluate, CMD_RAW_ARGS),
    SCALAR("sqrt", 1, 1, cmd_sqrt, 0),
    SCALAR("Squared", 1, 1, cmd_sqrt, 0),
    SCALAR("Dt", -1, 0, cmd_dt, 0),
    SCALAR("D", 2, 2, cmd_d, 0),
    SCALAR("Explicit", 1, MANY, cmd_explicit, 0),
    SCALAR("Expand", 1, 1, cmd_expand, 0),
    SCALAR("Factor", 1, MANY, cmd_factor, 0),
    SCALAR("FactorQuadratic", 1, MANY, cmd_factor, 0),
    SCALAR("EvaluateToNumber", 1, 1, cmd_to_number, 0),
    SCALAR("EvaluateAtInput", 1, 1, cmd_to_number, 0),
    {NULL, CMD_METHOD, 0, 0, 0, NULL, NULL, NULL, 0, 0, NULL, NULL}};

const Cmd *cmd_find(const char *name, CmdKind kind)
{
    for (const Cmd *c = cmd_table; c->name; c++)
        if (c->kind == kind && name_eq(c->name, name))
            return c;
    return NULL;
}

unsigned cmd_receiver_class(const Val *r)
{
    if (r->kind == V_FRAME)
        return r->f->body ? RV_BODY : RV_FRAME;
    if (r->kind == V_POINT)
        return r->p->particle ? RV_PARTICLE : RV_POINT;
    return r->kind == V_SET ? RV_SYSTEM : 0;
}

const char *cmd_receivers_text(unsigned recv)
{
    static const struct { unsigned bit; const char *text; } names[] = {
        {RV_FRAME, "a frame"}, {RV_BODY, "a rigid body"}, {RV_POINT, "a point"}, {RV_PARTICLE, "a particle"}, {RV_SYSTEM, "System"}};
    const char *out = "";
    int n = 0, k = 0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        n += (recv & names[i].bit) != 0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (recv & names[i].bit) {
            k++;
            out = arena_printf("%s%s%s", out, k == 1 ? "" : k == n ? " or " : ", ", names[i].text);
        }
    return out;
}

/* ---- dispatch ---- */

/* a receiver the command does not take (c->why says what it needs), or a name that is no command */
static Val *not_a_command(Val *r, Ast *a, const Cmd *c, LowerCtx *lc)
{
    if (c && c->why && r->kind != V_SET)
        diag_error(a->a->loc, "'%s' is %s; %s", cmd_val_name(r, a->a), cmd_object_desc(r), arena_printf(c->why, a->text));
    else if (c && r->kind == V_SET)
        diag_error(a->name_loc, "'%s' is not a command of System; it is a command of %s", c->name, cmd_receivers_text(c->recv));
    else if (c && cmd_receiver_class(r)) {
        /* a known command on the wrong kind of object: which objects take it, and for a point
         * command on a frame or body, its points (B.GetVelocity(N) means Bcm's or Bo's) */
        const char *pts = "";
        if (r->kind == V_FRAME && (c->recv & RV_POINTS) && !(c->recv & RV_FRAMES))
            pts = r->f->body ? arena_printf(" (%scm.%s or %so.%s)", r->f->name, c->name, r->f->name, c->name)
                             : arena_printf(" (%so.%s)", r->f->name, c->name);
        diag_error(a->name_loc, "'%s' is %s; '%s' is a command of %s%s", cmd_val_name(r, a->a), cmd_object_desc(r),
                   c->name, cmd_receivers_text(c->recv), pts);
    }
    else if (c || ev_is_later_cmd(a->text))
        diag_error(a->name_loc, "'%s' is not supported by this version of mgc", c ? c->name : a->text);
    else {
        /* language.md, "Diagnostics": an unknown command, with the nearest command of this receiver */
        unsigned cls = cmd_receiver_class(r);
        PtrVec names = {0};
        for (const Cmd *t = cmd_table; t->name; t++)
            if (t->kind == CMD_METHOD && (t->recv & cls))
                vec_push(&names, (void *)t->name);
        const char *hint = diag_hint(a->text, (const char *const *)names.v, names.n);
        if (r->kind == V_SET)
            diag_error(a->name_loc, "'%s' is not a command of System%s", a->text, hint);
        else
            diag_error(a->name_loc, "'%s' is not a command of '%s'%s", a->text, cmd_val_name(r, a->a), hint);
    }
    lc->failed = 1;
    return NULL;
}

Val *ev_method(Eval *ev, Ast *a, LowerCtx *lc, int stmt)
{
    (void)stmt;
    const Cmd *c = cmd_find(a->text, CMD_METHOD);
    cmd_ensure_mech(ev);
    if (!(c && (c->flags & CMD_NO_N)) && !cmd_need_N(a->loc, lc))
        return NULL;
    Val *r = ev_object_value(ev, a->a, lc);
    if (!r)
        return NULL;
    if (r->kind == V_SET && r->set->n < 0) {
        /* System(Q1, Tip): a member that is not a particle or a body */
        cmd_as_set(r->el[0], a->a->args[r->rows], c ? c->what : NULL, lc);
        return NULL;
    }
    if (!c || (!(c->flags & CMD_OWN_RECV) && !(c->recv & cmd_receiver_class(r))))
        return not_a_command(r, a, c, lc);
    if (c->lo >= 0 && !cmd_nargs(a, c->lo, c->hi, c->usage, lc))
        return NULL;
    return c->fn(ev, r, a, c, lc);
}

Val *ev_mech_call(Eval *ev, Ast *a, LowerCtx *lc, int stmt, int *handled)
{
    (void)stmt;
    const Cmd *c = cmd_find(a->text, CMD_FUNC);
    *handled = 0;
    if (!c || ((c->flags & CMD_COUNT_SELECTS) && (a->nargs < c->lo || a->nargs > c->hi)))
        return NULL;
    *handled = 1;
    if (!(c->flags & CMD_NO_N) && !cmd_need_N(a->loc, lc))
        return NULL;
    if (c->lo >= 0 && !(c->flags & CMD_COUNT_SELECTS) && !cmd_nargs(a, c->lo, c->hi, c->usage, lc))
        return NULL;
    return c->fn(ev, NULL, a, c, lc);
}

/* mgc --commands: one line per command, "Name<TAB>method<TAB>receivers<TAB>lo..hi" or
 * "Name<TAB>function<TAB>-<TAB>lo..hi" (hi "n": any number); read by tests/e2e/core_checklist.sh */
void ev_list_commands(FILE *out)
{
    for (const Cmd *c = cmd_table; c->name; c++) {
        int dup = 0;
        for (const Cmd *d = cmd_table; d < c && !dup; d++)
            dup = name_eq(d->name, c->name) && (d->kind == CMD_METHOD) == (c->kind == CMD_METHOD);
        if (dup)
            continue;
        const Cmd *s = c->kind == CMD_FUNC ? cmd_find(c->name, CMD_SCALAR) : NULL;
        int lo = c->lo, hi = c->hi;
        if (s && s->lo >= 0 && (lo < 0 || s->lo < lo))
            lo = s->lo;
        fprintf(out, "%s\t%s\t%s\t", c->name, c->kind == CMD_METHOD ? "method" : "function",
                c->kind == CMD_METHOD ? cmd_receivers_text(c->recv) : "-");
        if (lo < 0)
            fprintf(out, "any\n");
        else if (hi == MANY)
            fprintf(out, "%d..n\n", lo);
        else
            fprintf(out, "%d..%d\n", lo, hi);
    }
}
