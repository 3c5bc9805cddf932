/* eval/mechcmd.c - the mechanics statements and functions of language.md
 * 1-7: declarations of frames, points, particles and bodies; rotations;
 * Translate and the Set/Get kinematics; forces and torques; mass and
 * inertia; the getters of 7.8; GetDynamics, Kane and Lagrange; vector
 * functions. */
#include "eval_int.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* case-insensitive strstr */
static int has_word(const char *s, const char *w)
{
    size_t n = strlen(w);
    for (; *s; s++)
        if (strncasecmp(s, w, n) == 0)
            return 1;
    return 0;
}

static const char axis_letter[3] = {'x', 'y', 'z'};

static Ex *apply_cb(Ex *e, void *ctx) { return ev_apply_defs(ctx, e); }
static Ex *explicit_cb(Ex *e, void *ctx)
{
    (void)ctx;
    return ex_explicit(e);
}

static int ensure_mech(Eval *ev)
{
    if (!mech)
        mech_init(apply_cb, ev);
    return 1;
}

static Val *fail_at(Loc loc, LowerCtx *lc)
{
    diag_error(loc, "%s", mech->err);
    lc->failed = 1;
    return NULL;
}

static int need_N(Loc loc, LowerCtx *lc)
{
    if (!mech || !mech->N) {
        diag_error(loc, "no NewtonianFrame has been declared");
        lc->failed = 1;
        return 0;
    }
    return 1;
}

/* ---- arguments ---- */

static const char *object_desc(Val *v)
{
    if (v->kind == V_FRAME)
        return v->f->body ? "a rigid body" : "a frame";
    if (v->kind == V_POINT)
        return v->p->particle ? "a particle" : "a point";
    return val_kind_name(v->kind);
}

static const char *val_name(Val *v, Ast *a)
{
    if (v->kind == V_FRAME)
        return v->f->name;
    if (v->kind == V_POINT)
        return v->p->name;
    return ast_source_text(a->loc);
}

static Val *arg(Eval *ev, Ast *a, LowerCtx *lc)
{
    return ev_value(ev, a, lc);
}

/* an argument of the given kind; cmd names the command in the message for a scalar or a
 * vector of the wrong kind, objects are named by what they are */
static Val *arg_of(Eval *ev, Ast *a, VKind want, const char *cmd, LowerCtx *lc)
{
    Val *v = arg(ev, a, lc);
    if (!v || v->kind == want)
        return v;
    if (want == V_FRAME || want == V_POINT)
        diag_error(a->loc, "'%s' is %s; a %s is expected here", val_name(v, a), object_desc(v),
                   want == V_FRAME ? "frame" : "point");
    else
        diag_error(a->loc, "%s expects %s, got %s", cmd, val_kind_name(want), val_kind_name(v->kind));
    lc->failed = 1;
    return NULL;
}

static Vec *arg_vec(Eval *ev, Ast *a, const char *cmd, LowerCtx *lc)
{
    Val *v = arg_of(ev, a, V_VECTOR, cmd, lc);
    return v ? v->v : NULL;
}

static Ex *arg_scalar(Eval *ev, Ast *a, const char *cmd, LowerCtx *lc)
{
    Val *v = arg_of(ev, a, V_SCALAR, cmd, lc);
    return v ? v->s : NULL;
}

static Frame *arg_frame(Eval *ev, Ast *a, LowerCtx *lc)
{
    Val *v = arg_of(ev, a, V_FRAME, NULL, lc);
    return v ? v->f : NULL;
}

static Point *arg_point(Eval *ev, Ast *a, LowerCtx *lc)
{
    Val *v = arg_of(ev, a, V_POINT, NULL, lc);
    return v ? v->p : NULL;
}

static int nargs_is(Ast *call, int lo, int hi, const char *usage, LowerCtx *lc)
{
    if (call->nargs >= lo && call->nargs <= hi)
        return 1;
    diag_error(call->name_loc, "%s expects %s", call->text, usage);
    lc->failed = 1;
    return 0;
}

static void respond_vec(Eval *ev, const char *name, Vec *v)
{
    if (ev->want_tr)
        tr_response(ev, name, vec_to_text(v));
}

static void respond_ex(Eval *ev, const char *name, Ex *e)
{
    if (ev->want_tr)
        tr_response(ev, name, ex_to_text(e));
}

/* ---- declarations ---- */

static Ent *new_object(Eval *ev, const char *name, Loc loc, EntKind kind, int created)
{
    Ent *e = ev_declare(ev, name, loc, kind);
    if (e)
        e->created = created;
    return e;
}

static Frame *declare_frame(Eval *ev, const char *name, Loc loc, int newtonian, int body)
{
    Ent *e = new_object(ev, name, loc, E_FRAME, 0);
    if (!e)
        return NULL;
    Frame *f = frame_new(e->name, newtonian, body);
    f->user = e;
    f->declared_line = loc.line;
    e->frame = f;
    e->body = body;
    Ent *o = new_object(ev, arena_printf("%so", e->name), loc, E_POINT, 1);
    if (o) {
        o->point = point_new(o->name, f, 0);
        o->point->user = o;
        f->origin = o->point;
    }
    if (body) {
        Ent *cm = new_object(ev, arena_printf("%scm", e->name), loc, E_POINT, 1);
        if (cm) {
            cm->point = point_new(cm->name, f, 0);
            cm->point->user = cm;
            cm->point->body = f;
            f->cm = cm->point;
        }
        if (f->origin)
            f->origin->body = f;
    }
    return f;
}

Ent *ev_declare_mech(Eval *ev, Keyword kw, AstItem *it)
{
    ensure_mech(ev);
    Ast *t = it ? it->target : NULL;
    LowerCtx lc = {0};
    if (it && (it->value || it->unit)) {
        diag_error(it->value ? it->eq_loc : it->unit->loc, "a declaration of an object takes no value");
        return NULL;
    }
    if (kw == KW_NEWTONIANFRAME || kw == KW_NEWTONIAN) {
        const char *name = t ? t->text : "N";
        Loc loc = t ? t->loc : ev->cur->kw_loc;
        if (t && (t->kind != AST_NAME || t->suffix)) {
            diag_error(t->loc, "NewtonianFrame expects a name");
            return NULL;
        }
        if (mech->N) {
            diag_error(loc, "a Newtonian frame is already declared ('%s' at line %d)", mech->N->name, mech->N->declared_line);
            return NULL;
        }
        declare_frame(ev, name, loc, 1, 0);
        return NULL;
    }
    if (!t) {
        diag_error(ev->cur->kw_loc, "%s expects a name", kw_name(kw));
        return NULL;
    }
    if (kw == KW_RIGIDFRAME || kw == KW_RIGIDFRAMES || kw == KW_RIGIDBODY || kw == KW_RIGIDBODIES) {
        int body = kw == KW_RIGIDBODY || kw == KW_RIGIDBODIES;
        if (t->kind == AST_NAME && !t->suffix) {
            declare_frame(ev, t->text, t->loc, 0, body);
        } else if (t->kind == AST_CALL && t->nargs == 1 && !body) {
            Frame *in = arg_frame(ev, t->args[0], &lc);
            Frame *f = declare_frame(ev, t->text, t->name_loc, 0, 0);
            if (f && in) {
                f->fixed_in = in;
                f->w = vec_zero();
                f->alf = vec_zero();
            }
        } else
            diag_error(t->loc, "%s expects a name", kw_name(kw));
        return NULL;
    }
    {
        int particle = kw == KW_PARTICLE || kw == KW_PARTICLES;
        Frame *in = NULL;
        const char *name;
        Loc loc;
        if (t->kind == AST_NAME && !t->suffix) {
            name = t->text;
            loc = t->loc;
        } else if (t->kind == AST_CALL && !particle && t->nargs <= 1) {
            name = t->text;
            loc = t->name_loc;
            if (t->nargs == 1 && !(in = arg_frame(ev, t->args[0], &lc)))
                return NULL;
        } else {
            diag_error(t->loc, "%s expects a name", kw_name(kw));
            return NULL;
        }
        Ent *e = new_object(ev, name, loc, E_POINT, 0);
        if (!e)
            return NULL;
        e->point = point_new(e->name, in, particle);
        e->point->user = e;
        e->particle = particle;
        return e;
    }
}

/* ---- mass and inertia ---- */

/* a mass or inertia argument: name = value [unit], a bare name (declared if
 * new), or an expression */
static Ex *mass_arg(Eval *ev, Ast *a, LowerCtx *lc)
{
    if (a->kind == AST_EQ) {
        Ast *n = a->a;
        if (n->kind != AST_NAME || n->suffix) {
            diag_error(n->loc, "a name is expected before '='");
            lc->failed = 1;
            return NULL;
        }
        Ast *val = a->b;
        AstUnit *unit = NULL;
        if (val->kind == AST_UNIT) {
            unit = val->unit;
            val = val->a;
        }
        Ex *v = ev_lower(ev, val, lc);
        if (!v)
            return NULL;
        double x = 0;
        if (!ev_literal(v) || !ev_numeric(ev, v, &x, NULL)) {
            diag_error(val->loc, "a numeric value is expected after '='");
            lc->failed = 1;
            return NULL;
        }
        double f = 1;
        UnitValue u;
        if (unit) {
            if (!ev_unit(ev, unit, &u)) {
                lc->failed = 1;
                return NULL;
            }
            f = u.factor;
        }
        Ent *e = ev_lookup(ev, n->text);
        if (e && e->kind != E_CONST) {
            diag_error(n->loc, "'%s' is already declared (as '%s' at line %d)", n->text, e->name, e->loc.line);
            lc->failed = 1;
            return NULL;
        }
        if (e && e->has_value && e->value != x * f)
            diag_warning(n->loc, "'%s' is redefined (first given at line %d)", e->name, e->loc.line);
        if (!e)
            e = ev_declare(ev, n->text, n->loc, E_CONST);
        if (!e) {
            lc->failed = 1;
            return NULL;
        }
        e->has_value = 1;
        e->value = x * f;
        if (unit) {
            e->dim_known = 1;
            e->dim = u.dim;
        }
        return ex_sym(e->d[0]);
    }
    if (a->kind == AST_NAME && !a->suffix && !ev_lookup(ev, a->text) && !name_eq(a->text, "pi") && !name_eq(a->text, "t")) {
        Ent *e = ev_declare(ev, a->text, a->loc, E_CONST);
        if (!e) {
            lc->failed = 1;
            return NULL;
        }
        return ex_sym(e->d[0]);
    }
    return ev_lower(ev, a, lc);
}

static int set_mass_cmd(Eval *ev, Val *r, Ast *call, LowerCtx *lc)
{
    if (!nargs_is(call, 1, 1, "one mass", lc))
        return 0;
    if (r->kind == V_POINT && !r->p->particle) {
        diag_error(call->a->loc, "'%s' is a point; SetMass needs a particle or a rigid body", r->p->name);
        lc->failed = 1;
        return 0;
    }
    if (r->kind != V_POINT && !(r->kind == V_FRAME && r->f->body)) {
        diag_error(call->a->loc, "'%s' is %s; SetMass needs a particle or a rigid body", val_name(r, call->a), object_desc(r));
        lc->failed = 1;
        return 0;
    }
    Ex *m = mass_arg(ev, call->args[0], lc);
    if (!m)
        return 0;
    if (m->kind == EX_NUM && num_sign(m->u.num) < 0)
        diag_warning(call->args[0]->loc, "the mass is negative");
    dims_kind(call->args[0]->loc, val_scalar(m), dims_of(1, 0, 0), "a mass");
    if (r->kind == V_POINT)
        r->p->mass = m;
    else
        r->f->mass = m;
    return 1;
}

/* I = sum Iij Ai> Aj> from 3 or 6 moments in frame a */
static Dyad *inertia_dyad(Frame *a, Ex **m, int n)
{
    Ex *I[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            I[i][j] = ex_zero;
    I[0][0] = m[0];
    I[1][1] = m[1];
    I[2][2] = m[2];
    if (n == 6) {
        I[0][1] = I[1][0] = m[3];
        I[1][2] = I[2][1] = m[4];
        I[2][0] = I[0][2] = m[5];
    }
    Dyad *d = dyad_zero();
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            if (!ex_is_zero(I[i][j]))
                d = dyad_add(d, dyad_scale(dyad_outer(vec_unit(a, i), vec_unit(a, j)), I[i][j]));
    return d;
}

static int set_inertia_cmd(Eval *ev, Val *r, Ast *call, int with_mass, LowerCtx *lc)
{
    if (r->kind != V_FRAME || !r->f->body) {
        diag_error(call->a->loc, "'%s' is %s; %s needs a rigid body", val_name(r, call->a), object_desc(r), call->text);
        lc->failed = 1;
        return 0;
    }
    Frame *b = r->f;
    int k = 0;
    if (with_mass) {
        if (call->nargs < 1) {
            diag_error(call->name_loc, "SetMassInertia expects a mass and 3 or 6 moments");
            lc->failed = 1;
            return 0;
        }
        Ex *m = mass_arg(ev, call->args[k++], lc);
        if (!m)
            return 0;
        b->mass = m;
    }
    /* optional point, then optional frame */
    Point *about = b->cm;
    Frame *in = b;
    if (k < call->nargs && call->args[k]->kind == AST_NAME && !call->args[k]->suffix) {
        Ent *e = ev_lookup(ev, call->args[k]->text);
        if (e && e->kind == E_POINT) {
            about = e->point;
            k++;
        }
    }
    if (k < call->nargs && call->args[k]->kind == AST_NAME && !call->args[k]->suffix) {
        Ent *e = ev_lookup(ev, call->args[k]->text);
        if (e && e->kind == E_FRAME) {
            in = e->frame;
            k++;
        }
    }
    int n = call->nargs - k;
    Dyad *I = NULL;
    if (n == 1) {
        Val *v = arg(ev, call->args[k], lc);
        if (!v)
            return 0;
        if (v->kind != V_DYADIC) {
            diag_error(call->name_loc, "SetInertia expects 3 or 6 moments, or one dyadic");
            lc->failed = 1;
            return 0;
        }
        I = v->d;
    } else if (n == 3 || n == 6) {
        Ex *m[6];
        for (int i = 0; i < n; i++)
            if (!(m[i] = mass_arg(ev, call->args[k + i], lc)))
                return 0;
        I = inertia_dyad(in, m, n);
    } else {
        diag_error(call->name_loc, "SetInertia expects 3 or 6 moments, or one dyadic");
        lc->failed = 1;
        return 0;
    }
    if (about != b->cm) {
        if (about->fixed_in != b && about->body != b) {
            diag_error(call->args[with_mass ? 1 : 0]->loc, "'%s' is not fixed in '%s'", about->name, b->name);
            lc->failed = 1;
            return 0;
        }
        /* parallel axes: I_cm = I_P - m (r.r 1 - r r), r = p_Dcm_P */
        Vec *rr;
        Ex *rdot;
        if (!b->mass) {
            diag_error(call->name_loc, "'%s' has no mass; use %s.SetMass(...) first", b->name, b->name);
            lc->failed = 1;
            return 0;
        }
        if (!point_position(about, b->cm, &rr) || !vec_dot(rr, rr, &rdot))
            return fail_at(call->name_loc, lc) != NULL;
        Dyad *shift = dyad_add(dyad_scale(dyad_unit(), rdot), dyad_scale(dyad_outer(rr, rr), ex_int(-1)));
        I = dyad_add(I, dyad_scale(shift, ex_neg(b->mass)));
    }
    b->inertia = I;
    return 1;
}

/* ---- rotations ---- */

static int parse_sequence(const char *s, int *body, int axes[3])
{
    int n = 0;
    if (strncasecmp(s, "Body", 4) == 0)
        *body = 1;
    else if (strncasecmp(s, "Space", 5) == 0)
        *body = 0;
    else
        return 0;
    const char *p = s + (*body ? 4 : 5);
    for (; *p; p++) {
        int a = *p == 'x' || *p == 'X' ? 0 : *p == 'y' || *p == 'Y' ? 1 : *p == 'z' || *p == 'Z' ? 2 : -1;
        if (a < 0 || n == 3 || (n > 0 && axes[n - 1] == a))
            return 0;
        axes[n++] = a;
    }
    return n;
}

static void respond_rotation(Eval *ev, Frame *b, Frame *a, int seq)
{
    if (!ev->want_tr)
        return;
    Ex *R[3][3];
    frame_rotation(b, a, R);
    if (seq) {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                respond_ex(ev, arena_printf("%s_%s[%d,%d]", b->name, a->name, i + 1, j + 1), R[i][j]);
    } else {
        char *m = "[";
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                m = arena_printf("%s%s%s", m, j ? ", " : i ? ";  " : "", ex_to_text(R[i][j]));
        tr_response(ev, arena_printf("%s_%s", b->name, a->name), arena_printf("%s]", m));
    }
    if (!b->w)
        return;
    Vec *w, *alf;
    if (frame_w(b, a, &w))
        respond_vec(ev, arena_printf("w_%s_%s>", b->name, a->name), w);
    if (!a->newtonian && mech->N && frame_w(b, mech->N, &w))
        respond_vec(ev, arena_printf("w_%s_%s>", b->name, mech->N->name), w);
    if (frame_alf(b, a, &alf))
        respond_vec(ev, arena_printf("alf_%s_%s>", b->name, a->name), alf);
    if (!a->newtonian && mech->N && frame_alf(b, mech->N, &alf))
        respond_vec(ev, arena_printf("alf_%s_%s>", b->name, mech->N->name), alf);
}

static void respond_rotation(Eval *ev, Frame *b, Frame *a, int seq);
static void respond_rotation_matrix_only(Eval *ev, Frame *b, Frame *a, int seq)
{
    Vec *w = b->w;
    b->w = NULL;
    respond_rotation(ev, b, a, seq);
    b->w = w;
}

static int check_orient(Frame *b, Frame *a, Ast *call, LowerCtx *lc)
{
    if (b->newtonian) {
        diag_error(call->a->loc, "'%s' is the Newtonian frame; it cannot be rotated", b->name);
        lc->failed = 1;
        return 0;
    }
    if (b == a) {
        diag_error(call->args[0]->loc, "'%s' cannot be rotated relative to itself", b->name);
        lc->failed = 1;
        return 0;
    }
    if (b->oriented) {
        diag_error(call->name_loc, "orientation of '%s' is already set (relative to '%s' at line %d)", b->name,
                   b->parent ? b->parent->name : "?", b->orient_line);
        lc->failed = 1;
        return 0;
    }
    for (Frame *x = a; x; x = x->parent)
        if (x == b) {
            diag_error(call->args[0]->loc, "rotating '%s' relative to '%s' would make a cycle", b->name, a->name);
            lc->failed = 1;
            return 0;
        }
    return 1;
}

static int rotate_cmd(Eval *ev, Frame *b, Ast *call, const char *m, LowerCtx *lc)
{
    /* RotateX / RotatePositiveX / RotateNegativeX / SetRotationMatrixX... / Rotate(A, seq, q...) */
    int matrix_only = strncasecmp(m, "SetRotationMatrix", 17) == 0;
    const char *rest = m + (matrix_only ? 17 : 6);
    int neg = 0;
    if (strncasecmp(rest, "Positive", 8) == 0)
        rest += 8;
    else if (strncasecmp(rest, "Negative", 8) == 0) {
        rest += 8;
        neg = 1;
    }
    if (b->fixed_in && !matrix_only) {
        diag_error(call->name_loc, "'%s' is fixed in '%s'; orient it with SetRotationMatrix* and constant angles", b->name,
                   b->fixed_in->name);
        lc->failed = 1;
        return 0;
    }
    if (strlen(rest) == 1) {
        int axis = rest[0] == 'x' || rest[0] == 'X' ? 0 : rest[0] == 'y' || rest[0] == 'Y' ? 1 : rest[0] == 'z' || rest[0] == 'Z' ? 2 : -1;
        if (axis < 0 || !nargs_is(call, 2, 2, "a frame and an angle", lc))
            return axis >= 0 ? 0 : -1;
        Frame *a = arg_frame(ev, call->args[0], lc);
        Ex *q = arg_scalar(ev, call->args[1], call->text, lc);
        if (!a || !q || !check_orient(b, a, call, lc))
            return 0;
        dims_angle(call->args[1]->loc, val_scalar(q), ast_source_text(call->args[1]->loc));
        if (neg)
            q = ex_neg(q);
        simple_rotation(b, a, axis, q, call->loc.line);
        if (matrix_only) {
            b->w = b->fixed_in ? vec_zero() : NULL;
        }
        respond_rotation(ev, b, a, 0);
        return 1;
    }
    if (*rest == 0 && !neg) {
        if (call->nargs < 3) {
            diag_error(call->name_loc, "%s expects a frame, a rotation sequence and its angles", call->text);
            lc->failed = 1;
            return 0;
        }
        Frame *a = arg_frame(ev, call->args[0], lc);
        if (!a)
            return 0;
        Ast *sq = call->args[1];
        int body, axes[3], n = 0;
        if (sq->kind == AST_NAME)
            n = parse_sequence(sq->text, &body, axes);
        if (!n) {
            diag_error(sq->loc, "'%s' is not a rotation sequence", ast_source_text(sq->loc));
            lc->failed = 1;
            return 0;
        }
        if (call->nargs != 2 + n) {
            diag_error(call->name_loc, "%s with %s expects %d angle%s", call->text, sq->text, n, n > 1 ? "s" : "");
            lc->failed = 1;
            return 0;
        }
        Ex *q[3];
        for (int i = 0; i < n; i++) {
            if (!(q[i] = arg_scalar(ev, call->args[2 + i], call->text, lc)))
                return 0;
            dims_angle(call->args[2 + i]->loc, val_scalar(q[i]), ast_source_text(call->args[2 + i]->loc));
        }
        if (!check_orient(b, a, call, lc))
            return 0;
        sequence_rotation(b, a, body, axes, n, q, !matrix_only, call->loc.line);
        if (matrix_only)
            b->w = b->fixed_in ? vec_zero() : NULL;
        respond_rotation(ev, b, a, n > 1);
        return 1;
    }
    return -1;
}

/* B.SetRotationMatrixODE( A, BodyXYZ, q1, q2, q3 ): B_A, and q1', q2', q3' from the
 * angular velocity set before (language.md 3.2) */
static int rotation_ode_cmd(Eval *ev, Frame *b, Ast *call, LowerCtx *lc)
{
    if (call->nargs < 3) {
        diag_error(call->name_loc, "SetRotationMatrixODE expects a frame, a rotation sequence and its angles");
        lc->failed = 1;
        return 0;
    }
    Frame *a = arg_frame(ev, call->args[0], lc);
    if (!a)
        return 0;
    if (!b->w || (b->parent && b->parent != a)) {
        diag_error(call->name_loc, "angular velocity of '%s' in '%s' is not set; use SetAngularVelocity first", b->name, a->name);
        lc->failed = 1;
        return 0;
    }
    Ast *sq = call->args[1];
    int body, axes[3], n = 0;
    if (sq->kind == AST_NAME)
        n = parse_sequence(sq->text, &body, axes);
    if (!n || call->nargs != 2 + n) {
        diag_error(sq->loc, n ? "%s with %s expects %d angles" : "'%s' is not a rotation sequence", n ? call->text : ast_source_text(sq->loc),
                   sq->text, n);
        lc->failed = 1;
        return 0;
    }
    Ex *q[3];
    Ast *qd[3];
    for (int i = 0; i < n; i++) {
        if (!(q[i] = arg_scalar(ev, call->args[2 + i], call->text, lc)))
            return 0;
        if (call->args[2 + i]->kind != AST_NAME) {
            diag_error(call->args[2 + i]->loc, "SetRotationMatrixODE needs the names of the angles");
            lc->failed = 1;
            return 0;
        }
        qd[i] = ast_un(AST_MARK, call->args[2 + i]->loc, call->args[2 + i]);
        qd[i]->marks = 1;
    }
    Vec *given = b->w;
    b->parent = NULL;
    b->oriented = 0;
    if (!check_orient(b, a, call, lc))
        return 0;
    sequence_rotation(b, a, body, axes, n, q, 1, call->loc.line);
    Vec *seq = b->w;
    b->w = given;
    b->alf = NULL;
    respond_rotation_matrix_only(ev, b, a, n > 1);
    /* Dot(w_given, Bi>) = Dot(w of the sequence, Bi>), i = x, y, z */
    Ex *eqs[3];
    Loc locs[3];
    for (int i = 0; i < 3; i++) {
        if (!vec_dot(vec_sub(given, seq), vec_unit(b, i), &eqs[i]))
            return fail_at(call->name_loc, lc) != NULL;
        locs[i] = call->name_loc;
    }
    return ev_solve_exprs(ev, ev->cur, eqs, locs, n == 3 ? 3 : n, qd, call->name_loc);
}

/* ---- kinematics of points ---- */

/* the frame B in which both P and O are fixed (language.md 4.2) */
static Frame *shared_frame(Point *p, Point *o)
{
    Frame *fp = p->fixed_in ? p->fixed_in : p->body;
    Frame *fo = o->fixed_in ? o->fixed_in : o->body;
    if (fp && fo && fp == fo)
        return fp;
    if (!fp && fo)
        return fo;
    return NULL;
}

static void respond_point(Eval *ev, Point *p, Point *from, int pos, int vel, int acc)
{
    if (!ev->want_tr)
        return;
    Vec *v;
    if (pos && from && point_position(p, from, &v))
        respond_vec(ev, arena_printf("p_%s_%s>", from->name, p->name), v);
    if (vel && point_velocity(p, mech->N, &v))
        respond_vec(ev, arena_printf("v_%s_%s>", p->name, mech->N->name), v);
    if (acc && point_acceleration(p, mech->N, &v))
        respond_vec(ev, arena_printf("a_%s_%s>", p->name, mech->N->name), v);
}

static int redefine_warn(Eval *ev, Vec *old, const char *name, Loc loc)
{
    (void)ev;
    if (old && ev->cur && ev->cur->op != ':')
        diag_warning(loc, "'%s' is redefined; use ':=' to redefine on purpose", name);
    return 1;
}

static int translate_cmd(Eval *ev, Point *p, Ast *call, const char *m, LowerCtx *lc)
{
    int translate = name_eq(m, "Translate"), setpos = name_eq(m, "SetPosition"), posvel = name_eq(m, "SetPositionVelocity");
    if (!nargs_is(call, 2, 2, "a point and a position vector", lc))
        return 0;
    Point *o = arg_point(ev, call->args[0], lc);
    Vec *r = arg_vec(ev, call->args[1], call->text, lc);
    if (!o || !r)
        return 0;
    dims_kind(call->args[1]->loc, val_vector(r), dims_of(0, 1, 0), "a position");
    if (o == p) {
        diag_error(call->args[0]->loc, "a point's position from itself is 0>");
        lc->failed = 1;
        return 0;
    }
    p->from = o;
    p->pos = r;
    if (setpos) {
        respond_point(ev, p, o, 1, 0, 0);
        return 1;
    }
    Vec *vo, *d;
    if (!point_velocity(o, mech->N, &vo))
        return fail_at(call->args[0]->loc, lc) != NULL;
    Frame *b = posvel ? shared_frame(p, o) : NULL;
    if (b) {
        Vec *w, *c;
        if (!frame_w(b, mech->N, &w) || !vec_cross(w, r, &c))
            return fail_at(call->name_loc, lc) != NULL;
        d = c;
    } else if (!vec_dt(r, mech->N, &d))
        return fail_at(call->name_loc, lc) != NULL;
    p->v = vec_apply(vec_add(vo, d));
    p->a = NULL;
    if (translate) {
        Vec *ao, *dv;
        if (!point_acceleration(o, mech->N, &ao) || !vec_dt(d, mech->N, &dv))
            return fail_at(call->name_loc, lc) != NULL;
        p->a = vec_apply(vec_add(ao, dv));
    }
    respond_point(ev, p, o, 1, 1, translate);
    return 1;
}

static int set_velocity_cmd(Eval *ev, Point *p, Ast *call, const char *m, LowerCtx *lc)
{
    int vel = has_word(m, "Velocity");
    int acc = has_word(m, "Acceleration");
    if (call->nargs == 3) {
        diag_error(call->name_loc, "'%s with an explicit frame' is not supported by this version of mgc", call->text);
        lc->failed = 1;
        return 0;
    }
    if (!nargs_is(call, 2, 2, "a frame and a vector (or a point)", lc))
        return 0;
    Frame *f = arg_frame(ev, call->args[0], lc);
    if (!f)
        return 0;
    if (!f->newtonian) {
        diag_error(call->args[0]->loc, "'SetVelocity in a frame other than the Newtonian one' is not supported by this version of mgc");
        lc->failed = 1;
        return 0;
    }
    Val *v = arg(ev, call->args[1], lc);
    if (!v)
        return 0;
    if (v->kind == V_POINT) {
        Point *o = v->p;
        Frame *b = shared_frame(p, o);
        if (!b) {
            diag_error(call->args[1]->loc, "'%s' and '%s' are not both fixed in one frame", p->name, o->name);
            lc->failed = 1;
            return 0;
        }
        Vec *r, *w, *vo, *c;
        if (!point_position(p, o, &r) || !frame_w(b, f, &w))
            return fail_at(call->name_loc, lc) != NULL;
        if (vel) {
            if (!point_velocity(o, f, &vo) || !vec_cross(w, r, &c))
                return fail_at(call->name_loc, lc) != NULL;
            redefine_warn(ev, p->v, arena_printf("v_%s_%s>", p->name, f->name), call->name_loc);
            p->v = vec_add(vo, c);
            p->a = NULL;
        }
        if (acc) {
            Vec *ao, *alf, *c1, *wr, *c2;
            if (!point_acceleration(o, f, &ao) || !frame_alf(b, f, &alf) || !vec_cross(alf, r, &c1) ||
                !vec_cross(w, r, &wr) || !vec_cross(w, wr, &c2))
                return fail_at(call->name_loc, lc) != NULL;
            p->a = vec_add(vec_add(ao, c1), c2);
        }
    } else if (v->kind == V_VECTOR) {
        if (vel) {
            redefine_warn(ev, p->v, arena_printf("v_%s_%s>", p->name, f->name), call->name_loc);
            p->v = v->v;
            p->a = NULL;
            if (acc) {
                Vec *d;
                if (!vec_dt(v->v, f, &d))
                    return fail_at(call->name_loc, lc) != NULL;
                p->a = d;
            }
        } else
            p->a = v->v;
    } else {
        diag_error(call->args[1]->loc, "%s expects a vector, got %s", call->text, val_kind_name(v->kind));
        lc->failed = 1;
        return 0;
    }
    respond_point(ev, p, NULL, 0, vel, acc);
    return 1;
}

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
    diag_error(call->a->loc, "'%s' is %s; %s needs a point, a particle or a rigid body", val_name(r, call->a),
               object_desc(r), call->text);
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
    if (!nargs_is(call, 1, 2, "a force vector, or a point and a force vector", lc))
        return 0;
    Point *p = force_point(r), *o = NULL;
    if (call->nargs == 2) {
        Val *ov = arg(ev, call->args[0], lc);
        if (!ov)
            return 0;
        if (ov->kind == V_POINT)
            o = ov->p;
        else if (ov->kind == V_FRAME && ov->f->body)
            o = ov->f->cm;
        else {
            diag_error(call->args[0]->loc, "'%s' is %s; a point is expected here", val_name(ov, call->args[0]), object_desc(ov));
            lc->failed = 1;
            return 0;
        }
    }
    Vec *F = arg_vec(ev, call->args[call->nargs - 1], "AddForce", lc);
    if (!F)
        return 0;
    dims_kind(call->args[call->nargs - 1]->loc, val_vector(F), dims_of(1, 1, -2), "a force");
    add_force(p, o, F);
    respond_vec(ev, o ? arena_printf("Force_%s_%s>", p->name, o->name) : arena_printf("Force_%s>", p->name), point_force(p, o));
    return 1;
}

static int spring_damper_cmd(Eval *ev, Val *r, Ast *call, int damper, LowerCtx *lc)
{
    if (!force_receiver(r, call, lc))
        return 0;
    if (!nargs_is(call, 2, damper ? 2 : 3, damper ? "a point and a damping constant" : "a point, a stiffness and an optional natural length", lc))
        return 0;
    if (r->kind == V_FRAME && !r->f->body) {
        diag_error(call->a->loc, "'%s' is a frame; apply a torque, or a force at one of its points", r->f->name);
        lc->failed = 1;
        return 0;
    }
    Point *p = force_point(r);
    Point *o = arg_point(ev, call->args[0], lc);
    Ex *k = arg_scalar(ev, call->args[1], call->text, lc);
    if (!o || !k)
        return 0;
    Vec *F;
    if (damper) {
        Vec *vp, *vo;
        if (!point_velocity(p, mech->N, &vp) || !point_velocity(o, mech->N, &vo))
            return fail_at(call->name_loc, lc) != NULL;
        F = vec_scale(vec_sub(vp, vo), ex_neg(k));
    } else {
        Vec *r2;
        if (!point_position(p, o, &r2))
            return fail_at(call->name_loc, lc) != NULL;
        Ex *Ln = ex_zero;
        if (call->nargs == 3 && !(Ln = arg_scalar(ev, call->args[2], call->text, lc)))
            return 0;
        if (ex_is_zero(Ln))
            F = vec_scale(r2, ex_neg(k));
        else {
            Ex *L;
            vec_magnitude(r2, &L);
            F = vec_scale(r2, ex_neg(ex_div(ex_mul(k, ex_sub(L, Ln)), L)));
        }
    }
    add_force(p, o, F);
    respond_vec(ev, arena_printf("Force_%s_%s>", p->name, o->name), point_force(p, o));
    return 1;
}

static int gravity_cmd(Eval *ev, Val *r, Ast *call, LowerCtx *lc)
{
    if (!nargs_is(call, 1, 1, "a gravitational acceleration vector", lc))
        return 0;
    Vec *g = arg_vec(ev, call->args[0], "AddForceGravity", lc);
    if (!g)
        return 0;
    ObjSet one = {0}, *s = r->set;
    MObj o;
    if (r->kind == V_POINT || r->kind == V_FRAME) {
        if ((r->kind == V_POINT && !r->p->particle) || (r->kind == V_FRAME && !r->f->body)) {
            diag_error(call->a->loc, "'%s' is %s; it has no mass, so no gravity force", val_name(r, call->a), object_desc(r));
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
            diag_error(call->name_loc, "'%s' has no mass; use %s.SetMass(...) first", name, name);
            lc->failed = 1;
            return 0;
        }
        Point *at = x->p ? x->p : x->b->cm;
        add_force(at, NULL, vec_scale(g, m));
        respond_vec(ev, arena_printf("Force_%s>", at->name), point_force(at, NULL));
    }
    return 1;
}

static int add_torque_cmd(Eval *ev, Val *r, Ast *call, LowerCtx *lc)
{
    if (r->kind != V_FRAME) {
        diag_error(call->a->loc, "'%s' is %s; apply a force to it, or a torque to a frame or body", val_name(r, call->a), object_desc(r));
        lc->failed = 1;
        return 0;
    }
    if (!nargs_is(call, 1, 2, "a torque vector, or a frame and a torque vector", lc))
        return 0;
    Frame *a = NULL;
    if (call->nargs == 2 && !(a = arg_frame(ev, call->args[0], lc)))
        return 0;
    Vec *T = arg_vec(ev, call->args[call->nargs - 1], "AddTorque", lc);
    if (!T)
        return 0;
    dims_kind(call->args[call->nargs - 1]->loc, val_vector(T), dims_of(1, 2, -2), "a torque");
    add_torque(r->f, a, T);
    respond_vec(ev, a ? arena_printf("Torque_%s_%s>", r->f->name, a->name) : arena_printf("Torque_%s>", r->f->name),
                frame_torque(r->f, a));
    return 1;
}

static int angular_cmd(Eval *ev, Frame *b, Ast *call, const char *m, LowerCtx *lc)
{
    int vel = has_word(m, "Velocity"), acc = has_word(m, "Acceleration");
    if (!nargs_is(call, 2, 2, "a frame and a vector", lc))
        return 0;
    Frame *a = arg_frame(ev, call->args[0], lc);
    Vec *w = arg_vec(ev, call->args[1], call->text, lc);
    if (!a || !w)
        return 0;
    if (b->fixed_in) {
        diag_error(call->name_loc, "'%s' is fixed in '%s'; orient it with SetRotationMatrix* and constant angles", b->name,
                   b->fixed_in->name);
        lc->failed = 1;
        return 0;
    }
    if (b->parent && b->parent != a) {
        int above = 0;
        for (Frame *x = b->parent; x; x = x->parent)
            above |= x == a;
        if (!above) {
            diag_error(call->args[0]->loc, "angular velocity of '%s' can only be set relative to a frame above it", b->name);
            lc->failed = 1;
            return 0;
        }
        /* w_B_P = w_B_A - w_P_A */
        Vec *wpa;
        if (vel && !frame_w(b->parent, a, &wpa))
            return fail_at(call->name_loc, lc) != NULL;
        if (vel)
            w = vec_sub(w, wpa);
    } else if (!b->parent) {
        b->parent = a;         /* an angular velocity without an orientation */
    }
    if (vel) {
        b->w = w;
        b->alf = NULL;
        if (acc) {
            Vec *d;
            if (!vec_dt(w, b, &d))
                return fail_at(call->name_loc, lc) != NULL;
            b->alf = d;
        }
    } else
        b->alf = w;
    Vec *x;
    if (vel && frame_w(b, a, &x))
        respond_vec(ev, arena_printf("w_%s_%s>", b->name, a->name), x);
    if (acc && frame_alf(b, a, &x))
        respond_vec(ev, arena_printf("alf_%s_%s>", b->name, a->name), x);
    return 1;
}

/* ---- getters of sets (language.md 7.8) ---- */

static ObjSet *as_set(Val *r, Ast *recv, const char *what, LowerCtx *lc)
{
    if (r->kind == V_SET)
        return r->set;
    if ((r->kind == V_POINT && r->p->particle) || (r->kind == V_FRAME && r->f->body)) {
        ObjSet *s = arena_alloc(sizeof *s);
        s->v = arena_alloc(sizeof *s->v);
        s->n = 1;
        s->v[0] = r->kind == V_POINT ? (MObj){r->p, NULL} : (MObj){NULL, r->f};
        return s;
    }
    const char *n = r->kind == V_VECTOR ? arena_printf("%s", ast_source_text(recv->loc)) : val_name(r, recv);
    const char *kind = r->kind == V_POINT ? "a point" : r->kind == V_FRAME ? "a frame" : val_kind_name(r->kind);
    if (what)
        diag_error(recv->loc, "'%s' is %s; it has no mass, so no %s", n, kind, what);
    else
        diag_error(recv->loc, "'%s' is %s; it has no mass", n, kind);
    lc->failed = 1;
    return NULL;
}

static const struct { const char *name; const char *what; } set_getters[] = {
    {"GetMass", NULL}, {"GetKineticEnergy", "kinetic energy"}, {"GetLinearMomentum", "linear momentum"},
    {"GetAngularMomentum", "angular momentum"}, {"GetCmPosition", "mass centre"},
    {"GetForceGravityPotentialEnergy", "gravity potential energy"}, {"GetPower", NULL},
    {"GetDynamics", NULL}, {"GetResultantForce", NULL}, {"GetResultantMoment", NULL}, {NULL, NULL}};

static Val *set_getter(Eval *ev, Val *r, Ast *call, int which, LowerCtx *lc)
{
    const char *m = set_getters[which].name;
    ObjSet *s;
    if ((name_eq(m, "GetPower") || name_eq(m, "GetDynamics") || name_eq(m, "GetResultantForce") || name_eq(m, "GetResultantMoment"))
        && r->kind == V_POINT && !r->p->particle) {
        /* forces act on points too */
        ObjSet *one = arena_alloc(sizeof *one);
        one->v = arena_alloc(sizeof *one->v);
        one->n = 1;
        one->v[0] = (MObj){r->p, NULL};
        s = one;
        if (name_eq(m, "GetDynamics") && !r->p->mass) {
            diag_error(call->a->loc, "'%s' has no mass; use %s.SetMass(...) first", r->p->name, r->p->name);
            lc->failed = 1;
            return NULL;
        }
    } else if (!(s = as_set(r, call->a, set_getters[which].what, lc)))
        return NULL;
    int ok = 0;
    Val *out = NULL;
    Ex *e;
    Vec *v;
    if (name_eq(m, "GetMass")) {
        if (nargs_is(call, 0, 0, "no arguments", lc) && (ok = set_mass(s, &e)))
            out = val_scalar(e);
    } else if (name_eq(m, "GetKineticEnergy")) {
        if (nargs_is(call, 0, 0, "no arguments", lc) && (ok = set_kinetic_energy(s, &e)))
            out = val_scalar(e);
    } else if (name_eq(m, "GetLinearMomentum")) {
        if (nargs_is(call, 0, 0, "no arguments", lc) && (ok = set_linear_momentum(s, &v)))
            out = val_vector(v);
    } else if (name_eq(m, "GetAngularMomentum") || name_eq(m, "GetCmPosition") || name_eq(m, "GetResultantMoment")) {
        if (!nargs_is(call, 1, 1, "a point", lc))
            return NULL;
        Point *o = arg_point(ev, call->args[0], lc);
        if (!o)
            return NULL;
        ok = name_eq(m, "GetAngularMomentum") ? set_angular_momentum(s, o, &v)
           : name_eq(m, "GetCmPosition") ? set_cm_position(s, o, &v) : set_resultant_moment(s, o, &v);
        if (ok)
            out = val_vector(v);
    } else if (name_eq(m, "GetForceGravityPotentialEnergy")) {
        if (!nargs_is(call, 2, 2, "a gravity vector and a point", lc))
            return NULL;
        Vec *g = arg_vec(ev, call->args[0], m, lc);
        Point *o = arg_point(ev, call->args[1], lc);
        if (!g || !o)
            return NULL;
        if ((ok = set_gravity_potential(s, g, o, &e)))
            out = val_scalar(e);
    } else if (name_eq(m, "GetPower")) {
        if (nargs_is(call, 0, 0, "no arguments", lc) && (ok = set_power(s, &e)))
            out = val_scalar(e);
    } else if (name_eq(m, "GetResultantForce")) {
        if (nargs_is(call, 0, 0, "no arguments", lc) && (ok = set_resultant_force(s, &v)))
            out = val_vector(v);
    } else if (name_eq(m, "GetDynamics")) {
        if (!nargs_is(call, 0, 1, "no arguments, or a point", lc))
            return NULL;
        if (call->nargs == 1) {
            Point *o = arg_point(ev, call->args[0], lc);
            if (!o)
                return NULL;
            ok = set_dynamics_moment(s, o, &v);
        } else
            ok = set_dynamics(s, &v);
        if (ok)
            out = val_vector(v);
    }
    if (lc->failed)
        return NULL;
    if (!ok)
        return fail_at(call->name_loc, lc);
    return out;
}

/* ---- generalized speeds and coordinates, Kane, Lagrange ---- */

static Ent *var_of(Eval *ev, Ast *a, int *marks, LowerCtx *lc)
{
    *marks = 0;
    if (a->kind == AST_MARK) {
        *marks = a->marks;
        a = a->a;
    }
    Ent *e = a->kind == AST_NAME && !a->suffix ? ev_lookup(ev, a->text) : NULL;
    if (!e || e->kind != E_VAR) {
        if (e && e->kind == E_FAILED) {
            lc->failed = 1;
            return NULL;
        }
        diag_error(a->loc, e ? "'%s' is not a variable" : "'%s' is not declared", a->kind == AST_NAME ? a->text : ast_source_text(a->loc));
        lc->failed = 1;
        return NULL;
    }
    return e;
}

static int gen_speeds_cmd(Eval *ev, Ast *call, LowerCtx *lc)
{
    for (int i = 0; i < call->nargs; i++) {
        int marks;
        Ent *e = var_of(ev, call->args[i], &marks, lc);
        if (!e)
            return 0;
        if (marks > 1 || marks > e->order) {
            diag_error(call->args[i]->loc, "a generalized speed is a variable or the first derivative of one");
            lc->failed = 1;
            return 0;
        }
        Sym *s = ev_deriv_sym(e, marks);
        for (int j = 0; j < ev->speeds.n; j++)
            if (ev->speeds.v[j] == s) {
                diag_error(call->args[i]->loc, "'%s' is already a generalized speed", s->name);
                lc->failed = 1;
                return 0;
            }
        vec_push(&ev->speeds, s);
    }
    ev->speeds_set = 1;
    return 1;
}

static int gen_coords_cmd(Eval *ev, Ast *call, LowerCtx *lc)
{
    for (int i = 0; i < call->nargs; i++) {
        int marks;
        Ent *e = var_of(ev, call->args[i], &marks, lc);
        if (!e)
            return 0;
        if (marks || e->order < 2) {
            diag_error(call->args[i]->loc, "a generalized coordinate is a variable of declared order 2 or more");
            lc->failed = 1;
            return 0;
        }
        for (int j = 0; j < ev->coords.n; j++)
            if (ev->coords.v[j] == e) {
                diag_error(call->args[i]->loc, "'%s' is already a generalized coordinate", e->name);
                lc->failed = 1;
                return 0;
            }
        vec_push(&ev->coords, e);
    }
    ev->coords_set = 1;
    return 1;
}

/* default coordinates: variables of order 2 whose second derivative is not defined */
static void default_coords(Eval *ev, PtrVec *out)
{
    if (ev->coords_set) {
        *out = ev->coords;
        return;
    }
    for (int i = 0; i < ev->ents.n; i++) {
        Ent *e = ev->ents.v[i];
        if (e->kind == E_VAR && e->order == 2 && !e->def[2] && !e->def[1] && !e->def[0])
            vec_push(out, e);
    }
}

static Val *array_of(int n, Ex **x)
{
    Val *v = arena_alloc(sizeof *v);
    v->kind = V_ARRAY;
    v->rows = n;
    v->el = arena_alloc((size_t)(n + 1) * sizeof *v->el);
    for (int i = 0; i < n; i++)
        v->el[i] = val_scalar(x[i]);
    return v;
}

static Val *kane_cmd(Eval *ev, Ast *call, LowerCtx *lc)
{
    if (!nargs_is(call, 0, 0, "no arguments", lc))
        return NULL;
    PtrVec speeds = {0};
    if (ev->speeds_set)
        speeds = ev->speeds;
    else {
        PtrVec q = {0};
        default_coords(ev, &q);
        for (int i = 0; i < q.n; i++)
            vec_push(&speeds, ev_deriv_sym(q.v[i], 1));
    }
    /* speeds made dependent leave the list */
    PtrVec u = {0};
    for (int i = 0; i < speeds.n; i++) {
        Sym *s = speeds.v[i];
        Ent *e = s->user;
        if (!e->def[s->order])
            vec_push(&u, s);
    }
    if (!u.n) {
        diag_error(call->name_loc, "no generalized speeds; use SetGeneralizedSpeed");
        lc->failed = 1;
        return NULL;
    }
    Ex **K;
    if (!kane_dynamics(u.n, (Sym **)u.v, &K))
        return fail_at(call->name_loc, lc);
    return array_of(u.n, K);
}

static Val *lagrange_cmd(Eval *ev, Ast *call, LowerCtx *lc)
{
    if (!nargs_is(call, 0, 1, "no arguments, or the potential energy (SystemPotential = U)", lc))
        return NULL;
    Ex *U = NULL;
    if (call->nargs == 1) {
        Ast *a = call->args[0];
        if (a->kind == AST_EQ) {
            if (a->a->kind != AST_NAME || !name_eq(a->a->text, "SystemPotential")) {
                diag_error(a->a->loc, "GetDynamicsLagrange takes SystemPotential = U");
                lc->failed = 1;
                return NULL;
            }
            a = a->b;
        }
        if (!(U = ev_lower(ev, a, lc)))
            return NULL;
        ev->potential = U;
        dims_kind(a->loc, val_scalar(U), dims_of(1, 2, -2), "the potential energy");
    }
    PtrVec q = {0};
    default_coords(ev, &q);
    if (!q.n) {
        diag_error(call->name_loc, "no generalized coordinates; use SetGeneralizedCoordinate");
        lc->failed = 1;
        return NULL;
    }
    Sym **qs = arena_alloc((size_t)q.n * sizeof *qs), **qd = arena_alloc((size_t)q.n * sizeof *qd);
    for (int i = 0; i < q.n; i++) {
        Ent *e = q.v[i];
        if (e->def[1]) {
            diag_error(call->name_loc, "'%s'' is defined at line %d; GetDynamicsLagrange needs %s' free", e->name, e->def_line[1], e->name);
            lc->failed = 1;
            return NULL;
        }
        qs[i] = ev_deriv_sym(e, 0);
        qd[i] = ev_deriv_sym(e, 1);
    }
    /* a motion constraint: a variable that is not a coordinate, whose rate a Solve or
     * SolveDt defined in the coordinates' rates (a velocity constraint) while the variable
     * itself is integrated; an auxiliary such as work' = power is not one */
    for (int i = 0; i < ev->ents.n; i++) {
        Ent *e = ev->ents.v[i];
        if (e->kind == E_VAR && e->unsolved) {
            lc->failed = 1;             /* its Solve failed and said why */
            return NULL;
        }
        if (e->kind != E_VAR || e->order < 1 || !e->def[1] || e->def[0] || !e->solved)
            continue;
        int coord = 0, dep = 0;
        for (int j = 0; j < q.n && !coord; j++)
            coord = q.v[j] == e;
        Ex *d = coord ? NULL : ex_explicit(e->def[1]);
        for (int j = 0; d && j < q.n && !dep; j++)
            dep = ex_depends_on(d, qd[j]);
        if (dep) {
            diag_error(call->name_loc, "GetDynamicsLagrange does not handle motion constraints ('%s'' is dependent)", e->name);
            lc->failed = 1;
            return NULL;
        }
    }
    if (U) {
        Ex *Ux = ex_explicit(U);
        for (int i = 0; i < q.n; i++)
            if (ex_depends_on(Ux, qd[i])) {
                diag_error(call->args[0]->loc, "the potential energy depends on '%s'; it must depend on coordinates only", qd[i]->name);
                lc->failed = 1;
                return NULL;
            }
    }
    Ex **L;
    if (U)      /* the coordinates that Solve defined (q2 = 3*q1) in U too */
        U = ev_apply_defs(ev, ex_explicit(U));
    if (!lagrange_dynamics(q.n, qs, qd, U, &L))
        return fail_at(call->name_loc, lc);
    return array_of(q.n, L);
}

/* ---- vector functions ---- */

Val *ev_mech_call(Eval *ev, Ast *a, LowerCtx *lc, int stmt, int *handled)
{
    const char *f = a->text;
    *handled = 1;
    if (name_eq(f, "System") && a->nargs > 0) {
        if (!need_N(a->loc, lc))
            return NULL;
        ObjSet *s = arena_alloc(sizeof *s);
        s->v = arena_alloc((size_t)a->nargs * sizeof *s->v);
        for (int i = 0; i < a->nargs; i++) {
            Val *v = arg(ev, a->args[i], lc);
            if (!v)
                return NULL;
            if (v->kind == V_POINT && v->p->particle)
                s->v[s->n++] = (MObj){v->p, NULL};
            else if (v->kind == V_FRAME && v->f->body)
                s->v[s->n++] = (MObj){NULL, v->f};
            else {
                Val *r = arena_alloc(sizeof *r);
                *r = *v;
                /* the member is refused by the getter with its reason; remember it */
                s->n = -1 - i;
                Val *out = arena_alloc(sizeof *out);
                out->kind = V_SET;
                out->set = s;
                out->el = arena_alloc(sizeof *out->el);
                out->el[0] = r;
                out->rows = i;
                return out;
            }
        }
        Val *out = arena_alloc(sizeof *out);
        out->kind = V_SET;
        out->set = s;
        return out;
    }
    if (name_eq(f, "Dot") || name_eq(f, "Cross")) {
        if (!nargs_is(a, 2, 2, "2 arguments", lc))
            return NULL;
        Val *x = arg(ev, a->args[0], lc), *y = arg(ev, a->args[1], lc);
        if (!x || !y)
            return NULL;
        if (name_eq(f, "Dot") && x->kind == V_DYADIC && y->kind == V_VECTOR) {
            Vec *r;
            return dyad_dot_vec(x->d, y->v, &r) ? val_vector(r) : fail_at(a->loc, lc);
        }
        if (name_eq(f, "Dot") && x->kind == V_VECTOR && y->kind == V_DYADIC) {
            Vec *r;
            return vec_dot_dyad(x->v, y->d, &r) ? val_vector(r) : fail_at(a->loc, lc);
        }
        if (x->kind != V_VECTOR || y->kind != V_VECTOR) {
            Ast *bad = x->kind != V_VECTOR ? a->args[0] : a->args[1];
            diag_error(bad->loc, "%s expects vectors, got %s", name_eq(f, "Dot") ? "Dot" : "Cross",
                       val_kind_name((x->kind != V_VECTOR ? x : y)->kind));
            lc->failed = 1;
            return NULL;
        }
        if (name_eq(f, "Dot")) {
            Ex *r;
            return vec_dot(x->v, y->v, &r) ? val_scalar(r) : fail_at(a->loc, lc);
        }
        Vec *r;
        return vec_cross(x->v, y->v, &r) ? val_vector(r) : fail_at(a->loc, lc);
    }
    if (name_eq(f, "Express")) {
        if (!nargs_is(a, 2, 2, "a vector or dyadic and a frame", lc))
            return NULL;
        Val *x = arg(ev, a->args[0], lc);
        Frame *fr = arg_frame(ev, a->args[1], lc);
        if (!x || !fr)
            return NULL;
        if (x->kind == V_VECTOR) {
            Vec *r;
            return vec_express(x->v, fr, &r) ? val_vector(r) : fail_at(a->loc, lc);
        }
        if (x->kind == V_DYADIC) {
            Dyad *r;
            if (!dyad_express(x->d, fr, &r))
                return fail_at(a->loc, lc);
            Val *v = arena_alloc(sizeof *v);
            v->kind = V_DYADIC;
            v->d = r;
            return v;
        }
        diag_error(a->args[0]->loc, "Express expects a vector or a dyadic, got %s", val_kind_name(x->kind));
        lc->failed = 1;
        return NULL;
    }
    if (name_eq(f, "GetMagnitude") || name_eq(f, "GetMagnitudeSquared") || name_eq(f, "GetUnitVector")) {
        if (!nargs_is(a, 1, 1, "one vector", lc))
            return NULL;
        Vec *v = arg_vec(ev, a->args[0], f, lc);
        if (!v)
            return NULL;
        Ex *d;
        if (!vec_dot(v, v, &d))
            return fail_at(a->loc, lc);
        if (name_eq(f, "GetMagnitudeSquared"))
            return val_scalar(d);
        Ex *m = ex_pow(d, ex_rat(1, 2));
        if (name_eq(f, "GetMagnitude"))
            return val_scalar(m);
        return val_vector(vec_scale(v, ex_powi(m, -1)));
    }
    if (name_eq(f, "GetAngleBetweenVectors") || name_eq(f, "GetAngleBetweenUnitVectors")) {
        if (!nargs_is(a, 2, 2, "2 vectors", lc))
            return NULL;
        Vec *x = arg_vec(ev, a->args[0], f, lc), *y = arg_vec(ev, a->args[1], f, lc);
        Ex *d, *xx, *yy;
        if (!x || !y)
            return NULL;
        if (!vec_dot(x, y, &d))
            return fail_at(a->loc, lc);
        if (name_eq(f, "GetAngleBetweenUnitVectors"))
            return val_scalar(ex_fn1(FN_ACOS, d));
        if (!vec_dot(x, x, &xx) || !vec_dot(y, y, &yy))
            return fail_at(a->loc, lc);
        return val_scalar(ex_fn1(FN_ACOS, ex_mul(d, ex_pow(ex_mul(xx, yy), ex_rat(-1, 2)))));
    }
    if (name_eq(f, "Dt") && a->nargs >= 1) {
        Val *x = arg(ev, a->args[0], lc);
        if (!x)
            return NULL;
        if (x->kind == V_VECTOR) {
            if (a->nargs != 2) {
                diag_error(a->loc, "Dt of a vector needs a frame: Dt(v>, N)");
                lc->failed = 1;
                return NULL;
            }
            Frame *fr = arg_frame(ev, a->args[1], lc);
            Vec *r;
            if (!fr)
                return NULL;
            return vec_dt(x->v, fr, &r) ? val_vector(vec_apply(r)) : fail_at(a->loc, lc);
        }
        if (x->kind == V_SCALAR && a->nargs == 1)
            return val_scalar(ev_apply_defs(ev, ex_dt(x->s)));
        if (x->kind == V_ARRAY && a->nargs == 1) {
            Val *r = array_of(0, NULL);
            r->rows = x->rows;
            r->el = arena_alloc((size_t)(x->rows + 1) * sizeof *r->el);
            for (int i = 0; i < x->rows; i++)
                r->el[i] = val_scalar(ev_apply_defs(ev, ex_dt(x->el[i]->s)));
            return r;
        }
        diag_error(a->loc, a->nargs == 2 ? "Dt(expr, frame) needs a vector" : "Dt expects one scalar");
        lc->failed = 1;
        return NULL;
    }
    if (name_eq(f, "D") && a->nargs == 2) {
        Val *x = arg(ev, a->args[0], lc);
        if (!x)
            return NULL;
        if (x->kind == V_VECTOR) {
            Ex *s = ev_lower(ev, a->args[1], lc);
            if (!s)
                return NULL;
            if (s->kind != EX_SYM) {
                diag_error(a->args[1]->loc, "D needs a variable, a derivative, a constant or t as its second argument");
                lc->failed = 1;
                return NULL;
            }
            return val_vector(vec_diff(x->v, s->u.sym));
        }
        *handled = 0;
        return NULL;
    }
    if (name_eq(f, "Explicit") && a->nargs >= 1) {
        Val *x = arg(ev, a->args[0], lc);
        if (!x)
            return NULL;
        if (x->kind == V_VECTOR)
            return val_vector(vec_map(x->v, explicit_cb, NULL));
        if (x->kind == V_SCALAR)
            return val_scalar(ex_explicit(x->s));
        if (x->kind == V_ARRAY) {
            Val *r = array_of(0, NULL);
            r->rows = x->rows;
            r->el = arena_alloc((size_t)(x->rows + 1) * sizeof *r->el);
            for (int i = 0; i < x->rows; i++)
                r->el[i] = x->el[i]->kind == V_SCALAR ? val_scalar(ex_explicit(x->el[i]->s)) : x->el[i];
            return r;
        }
        return x;
    }
    if (name_eq(f, "GetDynamicsLagrange")) {
        if (!need_N(a->loc, lc))
            return NULL;
        return lagrange_cmd(ev, a, lc);
    }
    if (name_eq(f, "SetGeneralizedSpeed") || name_eq(f, "SetGeneralizedSpeeds")) {
        gen_speeds_cmd(ev, a, lc);
        return stmt ? NULL : NULL;
    }
    if (name_eq(f, "SetGeneralizedCoordinate") || name_eq(f, "SetGeneralizedCoordinates")) {
        gen_coords_cmd(ev, a, lc);
        return NULL;
    }
    *handled = 0;
    return NULL;
}

/* ---- methods ---- */

/* a getter's vector, or its magnitude (GetSpeed, GetAngularSpeed) */
static Val *vector_or_size(Vec *v, int size)
{
    if (!size)
        return val_vector(v);
    Ex *s;
    vec_magnitude(v, &s);
    return val_scalar(s);
}

static Val *receiver(Eval *ev, Ast *r, LowerCtx *lc)
{
    Val *v = ev_value(ev, r, lc);
    return v;
}

Val *ev_method(Eval *ev, Ast *a, LowerCtx *lc, int stmt)
{
    const char *m = a->text;
    ensure_mech(ev);
    if (!need_N(a->loc, lc))
        return NULL;
    Val *r = receiver(ev, a->a, lc);
    if (!r)
        return NULL;
    if (r->kind == V_SET && r->set->n < 0) {
        /* System(Q1, Tip): a member that is not a particle or a body */
        Val *bad = r->el[0];
        Ast *recv = a->a->args[r->rows];
        int which = -1;
        for (int i = 0; set_getters[i].name; i++)
            if (name_eq(m, set_getters[i].name))
                which = i;
        as_set(bad, recv, which >= 0 ? set_getters[which].what : NULL, lc);
        return NULL;
    }
    for (int i = 0; set_getters[i].name; i++)
        if (name_eq(m, set_getters[i].name))
            return set_getter(ev, r, a, i, lc);
    if (name_eq(m, "GetDynamicsKane") || name_eq(m, "GetKaneDynamics")) {
        if (r->kind != V_SET || !r->set->all) {
            diag_error(a->name_loc, "'GetDynamicsKane on a receiver other than System' is not supported by this version of mgc");
            lc->failed = 1;
            return NULL;
        }
        return kane_cmd(ev, a, lc);
    }
    if (name_eq(m, "GetDynamicsLagrange"))
        return lagrange_cmd(ev, a, lc);
    if (name_eq(m, "AddForceGravity")) {
        gravity_cmd(ev, r, a, lc);
        return NULL;
    }
    if (r->kind == V_SET) {
        diag_error(a->name_loc, "'%s' is not a command of System", m);
        lc->failed = 1;
        return NULL;
    }
    /* commands of frames and bodies */
    if (r->kind == V_FRAME) {
        Frame *b = r->f;
        if (strncasecmp(m, "Rotate", 6) == 0 || strncasecmp(m, "SetRotationMatrix", 17) == 0) {
            if (strncasecmp(m, "SetRotationMatrixODE", 20) == 0) {
                rotation_ode_cmd(ev, b, a, lc);
                return NULL;
            }
            int k = rotate_cmd(ev, b, a, m, lc);
            if (k >= 0)
                return NULL;
        }
        if (name_eq(m, "SetAngularVelocity") || name_eq(m, "SetAngularVelocityAcceleration") || name_eq(m, "SetAngularAcceleration")) {
            angular_cmd(ev, b, a, m, lc);
            return NULL;
        }
        if (name_eq(m, "GetAngularVelocity") || name_eq(m, "GetAngularAcceleration") || name_eq(m, "GetAngularSpeed")
            || name_eq(m, "GetRotationMatrix")) {
            if (!nargs_is(a, 1, 1, "a frame", lc))
                return NULL;
            Frame *f = arg_frame(ev, a->args[0], lc);
            Vec *v;
            if (!f)
                return NULL;
            if (name_eq(m, "GetRotationMatrix")) {
                Ex *R[3][3];
                if (!frame_rotation(b, f, R))
                    return fail_at(a->loc, lc);
                Val *mv = arena_alloc(sizeof *mv);
                mv->kind = V_MATRIX;
                mv->rows = mv->cols = 3;
                mv->el = arena_alloc(9 * sizeof *mv->el);
                for (int i = 0; i < 9; i++)
                    mv->el[i] = val_scalar(R[i / 3][i % 3]);
                return mv;
            }
            int ok = name_eq(m, "GetAngularAcceleration") ? frame_alf(b, f, &v) : frame_w(b, f, &v);
            return ok ? vector_or_size(v, name_eq(m, "GetAngularSpeed")) : fail_at(a->loc, lc);
        }
        if (name_eq(m, "AddTorque")) {
            add_torque_cmd(ev, r, a, lc);
            return NULL;
        }
        if (name_eq(m, "GetPartialAngularVelocity")) {
            if (!nargs_is(a, 1, 2, "a frame and a speed", lc))
                return NULL;
            Frame *f = arg_frame(ev, a->args[0], lc);
            Vec *w;
            if (!f)
                return NULL;
            if (!frame_w(b, f, &w))
                return fail_at(a->loc, lc);
            if (a->nargs == 2) {
                Ex *u = ev_lower(ev, a->args[1], lc);
                if (!u || u->kind != EX_SYM)
                    return NULL;
                return val_vector(vec_diff(w, u->u.sym));
            }
        }
        if (name_eq(m, "SetInertia") || name_eq(m, "SetMassInertia")) {
            set_inertia_cmd(ev, r, a, name_eq(m, "SetMassInertia"), lc);
            return NULL;
        }
    }
    if (name_eq(m, "SetMass")) {
        set_mass_cmd(ev, r, a, lc);
        return NULL;
    }
    if (name_eq(m, "AddForce")) {
        add_force_cmd(ev, r, a, lc);
        return NULL;
    }
    if (name_eq(m, "AddForceSpring") || name_eq(m, "AddForceDamper")) {
        spring_damper_cmd(ev, r, a, name_eq(m, "AddForceDamper"), lc);
        return NULL;
    }
    if (name_eq(m, "SetInertia") || name_eq(m, "SetMassInertia")) {
        set_inertia_cmd(ev, r, a, name_eq(m, "SetMassInertia"), lc);
        return NULL;
    }
    if (r->kind == V_POINT) {
        Point *p = r->p;
        if (name_eq(m, "Translate") || name_eq(m, "SetPosition") || name_eq(m, "SetPositionVelocity")) {
            translate_cmd(ev, p, a, m, lc);
            return NULL;
        }
        if (name_eq(m, "SetVelocity") || name_eq(m, "SetAcceleration") || name_eq(m, "SetVelocityAcceleration")) {
            set_velocity_cmd(ev, p, a, m, lc);
            return NULL;
        }
        if (name_eq(m, "GetPosition") || name_eq(m, "GetDistance") || name_eq(m, "GetDistanceSquared")) {
            if (!nargs_is(a, 1, 1, "a point", lc))
                return NULL;
            Point *o = arg_point(ev, a->args[0], lc);
            Vec *v;
            Ex *d;
            if (!o)
                return NULL;
            if (!point_position(p, o, &v))
                return fail_at(a->loc, lc);
            if (name_eq(m, "GetPosition"))
                return val_vector(v);
            vec_dot(v, v, &d);
            return val_scalar(name_eq(m, "GetDistance") ? ex_pow(d, ex_rat(1, 2)) : d);
        }
        if (name_eq(m, "GetVelocity") || name_eq(m, "GetAcceleration") || name_eq(m, "GetSpeed")) {
            if (!nargs_is(a, 1, 1, "a frame", lc))
                return NULL;
            Frame *f = arg_frame(ev, a->args[0], lc);
            Vec *v;
            if (!f)
                return NULL;
            int ok = name_eq(m, "GetAcceleration") ? point_acceleration(p, f, &v) : point_velocity(p, f, &v);
            return ok ? vector_or_size(v, name_eq(m, "GetSpeed")) : fail_at(a->loc, lc);
        }
        if (name_eq(m, "GetPartialVelocity")) {
            if (!nargs_is(a, 1, 2, "a frame and a speed", lc))
                return NULL;
            Frame *f = arg_frame(ev, a->args[0], lc);
            Vec *v;
            if (!f)
                return NULL;
            if (!point_velocity(p, f, &v))
                return fail_at(a->loc, lc);
            if (a->nargs == 2) {
                Ex *u = ev_lower(ev, a->args[1], lc);
                if (!u)
                    return NULL;
                if (u->kind != EX_SYM) {
                    diag_error(a->args[1]->loc, "GetPartialVelocity expects a generalized speed");
                    lc->failed = 1;
                    return NULL;
                }
                return val_vector(vec_diff(v, u->u.sym));
            }
            Val *arr = arena_alloc(sizeof *arr);
            arr->kind = V_ARRAY;
            arr->rows = ev->speeds.n;
            arr->el = arena_alloc((size_t)(ev->speeds.n + 1) * sizeof *arr->el);
            for (int i = 0; i < ev->speeds.n; i++)
                arr->el[i] = val_vector(vec_diff(v, ev->speeds.v[i]));
            return arr;
        }
    }
    (void)stmt;
    (void)axis_letter;
    diag_error(a->name_loc, "'%s' is not supported by this version of mgc", m);
    lc->failed = 1;
    return NULL;
}

/* ---- assignments to kinematic, force and vector names ---- */

static Ent *obj_ent(Eval *ev, const char *name)
{
    Ent *e = ev_lookup(ev, name);
    return e && (e->kind == E_FRAME || e->kind == E_POINT) ? e : NULL;
}

static int split_objects(Eval *ev, const char *s, Ent **x, Ent **y)
{
    int ways = 0;
    for (const char *u = strchr(s, '_'); u; u = strchr(u + 1, '_')) {
        Ent *a = obj_ent(ev, arena_strndup(s, (size_t)(u - s))), *b = obj_ent(ev, u + 1);
        if (a && b) {
            *x = a;
            *y = b;
            ways++;
        }
    }
    return ways;
}

int ev_assign_mech(Eval *ev, Stmt *s, Ast *lhs, int *handled)
{
    ensure_mech(ev);
    *handled = 1;
    const char *name = lhs->text;
    LowerCtx lc = {0};
    if (!lhs->suffix) {
        Ent *x, *y;
        if (split_objects(ev, name, &x, &y) == 1 && x->kind == E_FRAME && y->kind == E_FRAME) {
            diag_error(lhs->loc, "'assignment to a rotation matrix' is not supported by this version of mgc");
            return 0;
        }
        *handled = 0;
        return 0;
    }
    Val *v = ev_value(ev, s->rhs, &lc);
    if (!v)
        return 0;
    int want = lhs->suffix == 1 ? V_VECTOR : V_DYADIC;
    if ((int)v->kind != want) {
        diag_error(s->op_loc, "cannot assign %s to the %s name '%s%s'", val_kind_name(v->kind), want == V_VECTOR ? "vector" : "dyadic",
                   name, lhs->suffix == 1 ? ">" : ">>");
        return 0;
    }
    const char *full = arena_printf("%s%s", name, lhs->suffix == 1 ? ">" : ">>");
    const char *u = strchr(name, '_');
    if (u && lhs->suffix == 1 && mech->N) {
        char *prefix = arena_strndup(name, (size_t)(u - name));
        const char *rest = u + 1;
        Ent *x = NULL, *y = NULL;
        Ent *one = obj_ent(ev, rest);
        int two = split_objects(ev, rest, &x, &y) == 1;
        int redef = s->op == '=';
        if ((name_eq(prefix, "Force") || name_eq(prefix, "Torque")) && (one || two)) {
            int torque = name_eq(prefix, "Torque");
            Force *old = NULL;
            (void)old;
            if (torque) {
                Frame *on = one ? one->frame : x->frame, *from = one ? NULL : y->frame;
                if (!on || (!one && !from)) {
                    diag_error(lhs->loc, "'%s' is not a torque name", full);
                    return 0;
                }
                Vec *cur = frame_torque(on, from);
                if (!vec_is_zero(cur) && redef)
                    diag_warning(lhs->loc, "'%s' is redefined; use ':=' to redefine on purpose", full);
                add_torque(on, from, vec_sub(v->v, cur));
                respond_vec(ev, full, frame_torque(on, from));
            } else {
                Point *on = one ? one->point : x->point, *from = one ? NULL : y->point;
                if (!on || (!one && !from)) {
                    diag_error(lhs->loc, "'%s' is not a force name", full);
                    return 0;
                }
                Vec *cur = point_force(on, from);
                if (!vec_is_zero(cur) && redef)
                    diag_warning(lhs->loc, "'%s' is redefined; use ':=' to redefine on purpose", full);
                add_force(on, from, vec_sub(v->v, cur));
                respond_vec(ev, full, point_force(on, from));
            }
            return 1;
        }
        if (two) {
            if (name_eq(prefix, "p") && x->kind == E_POINT && y->kind == E_POINT) {
                if (y->point->pos && y->point->from == x->point && redef)
                    diag_warning(lhs->loc, "'%s' is redefined; use ':=' to redefine on purpose", full);
                y->point->from = x->point;
                y->point->pos = v->v;
                respond_vec(ev, full, v->v);
                return 1;
            }
            if ((name_eq(prefix, "v") || name_eq(prefix, "a")) && x->kind == E_POINT && y->kind == E_FRAME) {
                if (!y->frame->newtonian) {
                    diag_error(lhs->loc, "'%s' can only be set in the Newtonian frame", full);
                    return 0;
                }
                int vel = name_eq(prefix, "v");
                if ((vel ? x->point->v : x->point->a) && redef)
                    diag_warning(lhs->loc, "'%s' is redefined; use ':=' to redefine on purpose", full);
                if (vel) {
                    x->point->v = v->v;
                    x->point->a = NULL;
                } else
                    x->point->a = v->v;
                respond_vec(ev, full, v->v);
                return 1;
            }
            if ((name_eq(prefix, "w") || name_eq(prefix, "alf")) && x->kind == E_FRAME && y->kind == E_FRAME) {
                Frame *b = x->frame, *a = y->frame;
                if (!b->parent)
                    b->parent = a;
                if (b->parent != a) {
                    diag_error(lhs->loc, "angular velocity of '%s' can only be set relative to a frame above it", b->name);
                    return 0;
                }
                if (name_eq(prefix, "w")) {
                    if (b->w && !b->oriented && redef)
                        diag_warning(lhs->loc, "'%s' is redefined; use ':=' to redefine on purpose", full);
                    b->w = v->v;
                    b->alf = NULL;
                } else
                    b->alf = v->v;
                respond_vec(ev, full, v->v);
                return 1;
            }
        }
    }
    /* an ordinary vector or dyadic name */
    Ent *e = ev_lookup(ev, full);
    if (e && e->kind == E_FAILED)
        return 0;
    if (e && e->kind != (lhs->suffix == 1 ? E_VEC : E_DYAD)) {
        diag_error(lhs->loc, "'%s' is already declared (as '%s' at line %d)", full, e->name, e->loc.line);
        return 0;
    }
    if (!e) {
        /* a unit vector or a created name is reserved */
        size_t n = strlen(name);
        if (lhs->suffix == 1 && n >= 2 && strchr("xyzXYZ", name[n - 1]) && obj_ent(ev, arena_strndup(name, n - 1))) {
            diag_error(lhs->loc, "'%s' is a reserved name", full);
            return 0;
        }
        e = ev_declare(ev, full, lhs->loc, lhs->suffix == 1 ? E_VEC : E_DYAD);
        if (!e)
            return 0;
    } else if (s->op == '=')
        diag_warning(lhs->loc, "'%s' is redefined; use ':=' to redefine on purpose", full);
    e->val = v;
    e->def_line[0] = s->line;
    ev_respond(ev, full, v);
    return 1;
}
