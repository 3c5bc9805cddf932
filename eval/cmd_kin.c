/* eval/cmd_kin.c - kinematics (language.md 3, 4): rotations, SetRotationMatrixODE,
 * Translate, SetPosition, Set*Velocity/Acceleration of points and frames. */
#include "cmd_kin.h"

#include "ent.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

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
    if (!frame_rotation(b, a, R))
        return;
    if (seq) {
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                cmd_respond_ex(ev, arena_printf("%s_%s[%d,%d]", b->name, a->name, i + 1, j + 1), R[i][j]);
    } else if (tr_responding(ev)) {
        ZpLine *m = zp_line();
        zp_text(m, "[");
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                if (i || j)
                    zp_text(m, j ? ", " : ";  ");
                zp_value(m, R[i][j]);
            }
        zp_text(m, "]");
        tr_respond(ev, arena_printf("%s_%s", b->name, a->name), m);
    }
    if (!b->w)
        return;
    Vec *w, *alf;
    if (frame_w(b, a, &w))
        cmd_respond_vec(ev, arena_printf("w_%s_%s>", b->name, a->name), w);
    if (!a->newtonian && mech->N && frame_w(b, mech->N, &w))
        cmd_respond_vec(ev, arena_printf("w_%s_%s>", b->name, mech->N->name), w);
    if (frame_alf(b, a, &alf))
        cmd_respond_vec(ev, arena_printf("alf_%s_%s>", b->name, a->name), alf);
    if (!a->newtonian && mech->N && frame_alf(b, mech->N, &alf))
        cmd_respond_vec(ev, arena_printf("alf_%s_%s>", b->name, mech->N->name), alf);
}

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

/* the word EulerParameters or its synonym Quaternion (3.2) in place of a rotation sequence */
static int is_euler_word(Ast *a)
{
    return a->kind == AST_NAME && !a->suffix && (strcasecmp(a->text, "EulerParameters") == 0 || strcasecmp(a->text, "Quaternion") == 0);
}

/* the four Euler parameters e0..e3, call->args[first...]: their values, and (u, when not NULL)
 * their derivatives' unknowns (Variables, for their ODEs) */
static int euler_args(Eval *ev, Ast *call, int first, Ex *e[4], Unknown *u, LowerCtx *lc)
{
    if (call->nargs != first + 4) {
        diag_error(call->name_loc, "%s with Euler parameters expects 4 of them (e0, e1, e2, e3)", call->text);
        lc->failed = 1;
        return 0;
    }
    for (int i = 0; i < 4; i++) {
        Ast *x = call->args[first + i];
        if (!(e[i] = cmd_arg_scalar(ev, x, call->text, lc)))
            return 0;
        if (!u)
            continue;
        if (x->kind != AST_NAME || x->suffix) {
            diag_error(x->loc, "%s needs the names of the Euler parameters", call->text);
            lc->failed = 1;
            return 0;
        }
        Ast *d = ast_un(AST_MARK, x->loc, x);
        d->marks = 1;
        if (!solve_unknown(ev, d, &u[i])) {
            lc->failed = 1;
            return 0;
        }
    }
    return 1;
}

/* SetRotationMatrixODE( A, EulerParameters, e0, e1, e2, e3 ), SetEulerParameterODE( A, e0, ... ):
 * B_A from the parameters, then e0'..e3' from the measures of w_B_A> (set before) along B's
 * axes (3.2).  first: the index of e0 among the arguments */
static int euler_ode(Eval *ev, Frame *b, Frame *a, Ast *call, int first, LowerCtx *lc)
{
    Ex *e[4], *w[3], *rate[4];
    Unknown u[4];
    if (!euler_args(ev, call, first, e, u, lc))
        return 0;
    Vec *given = b->w;
    b->parent = NULL;
    b->oriented = 0;
    if (!check_orient(b, a, call, lc))
        return 0;
    euler_rotation(b, a, e, call->loc.line);
    b->w = given;
    for (int i = 0; i < 4; i++)
        b->euler[i] = u[i].e->d[0];
    respond_rotation_matrix_only(ev, b, a, 1);
    for (int i = 0; i < 3; i++)
        if (!vec_dot(given, vec_unit(b, i), &w[i]))
            return cmd_fail(call->name_loc, lc) != NULL;
    euler_rates(e, w, rate);
    for (int i = 0; i < 4; i++)
        ent_define(ev, u[i].e, 1, ev_apply_defs(ev, rate[i]), ev->cur, '=', u[i].loc);
    return 1;
}

/* B.Rotate( A, u>, q ), B.SetRotationMatrix( A, u>, q ): by q about u> / GetMagnitude(u>), whose
 * measures in A must not change (3.2) */
static int axis_cmd(Eval *ev, Frame *b, Frame *a, Ast *call, int matrix_only, LowerCtx *lc)
{
    Vec *v = cmd_arg_vec(ev, call->args[1], call->text, lc), *va;
    if (!v)
        return 0;
    if (call->nargs != 3) {
        diag_error(call->name_loc, "%s with an axis expects 1 angle", call->text);
        lc->failed = 1;
        return 0;
    }
    Ex *q = cmd_arg_scalar(ev, call->args[2], call->text, lc);
    if (!q)
        return 0;
    dims_angle(call->args[2]->loc, val_scalar(q), ast_source_text(call->args[2]->loc));
    if (!check_orient(b, a, call, lc))
        return 0;
    if (!vec_express(v, a, &va))
        return cmd_fail(call->args[1]->loc, lc) != NULL;
    Ex *u[3] = {ex_zero, ex_zero, ex_zero}, *m2 = ex_zero;
    for (int k = 0; k < va->n; k++)
        u[va->t[k].i] = ev_apply_defs(ev, va->t[k].c);
    for (int i = 0; i < 3; i++) {
        if (!ex_is_zero(ev_apply_defs(ev, ex_dt(u[i])))) {
            diag_error(call->args[1]->loc, "the axis of %s must be fixed in '%s'", call->text, a->name);
            lc->failed = 1;
            return 0;
        }
        m2 = ex_add(m2, ex_mul(u[i], u[i]));
    }
    if (ex_is_zero(m2)) {
        diag_error(call->args[1]->loc, "the axis of %s is 0>", call->text);
        lc->failed = 1;
        return 0;
    }
    if (!ex_is_one(m2)) {
        Ex *inv = ex_pow(m2, ex_rat(-1, 2));
        for (int i = 0; i < 3; i++)
            u[i] = ex_mul(u[i], inv);
    }
    axis_rotation(b, a, u, q, !matrix_only, call->loc.line);
    if (matrix_only)
        b->w = b->fixed_in ? vec_zero() : NULL;
    respond_rotation(ev, b, a, 0);
    return 1;
}

/* RotateX / RotatePositiveX / RotateNegativeX / SetRotationMatrixX... / Rotate(A, seq, q...):
 * variant ROT_X, ROT_Y, ROT_Z or ROT_SEQ, with ROT_NEG (the angle is -q) and ROT_MATRIX (B_A only) */
static int rotate_cmd(Eval *ev, Frame *b, Ast *call, int variant, LowerCtx *lc)
{
    int matrix_only = (variant & ROT_MATRIX) != 0, neg = (variant & ROT_NEG) != 0, axis = variant & ROT_AXIS;
    if (b->fixed_in && !matrix_only) {
        diag_error(call->name_loc, "'%s' is fixed in '%s'; orient it with SetRotationMatrix* and constant angles", b->name,
                   b->fixed_in->name);
        lc->failed = 1;
        return 0;
    }
    if (axis != ROT_SEQ) {
        Frame *a = cmd_arg_frame(ev, call->args[0], lc);
        Ex *q = cmd_arg_scalar(ev, call->args[1], call->text, lc);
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
    Frame *a = cmd_arg_frame(ev, call->args[0], lc);
    if (!a)
        return 0;
    Ast *sq = call->args[1];
    int body, axes[3], n = 0;
    if (is_euler_word(sq)) {
        if (!matrix_only) {
            diag_error(sq->loc, "'%s' is not a rotation sequence; Euler parameters orient a frame with SetRotationMatrix or "
                       "SetRotationMatrixODE", sq->text);
            lc->failed = 1;
            return 0;
        }
        Ex *e[4];
        if (!euler_args(ev, call, 2, e, NULL, lc) || !check_orient(b, a, call, lc))
            return 0;
        euler_rotation(b, a, e, call->loc.line);
        b->w = b->fixed_in ? vec_zero() : NULL;
        respond_rotation(ev, b, a, 1);
        return 1;
    }
    if (sq->kind != AST_NAME || sq->suffix)
        return axis_cmd(ev, b, a, call, matrix_only, lc);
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
        if (!(q[i] = cmd_arg_scalar(ev, call->args[2 + i], call->text, lc)))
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

/* B.SetRotationMatrixODE( A, BodyXYZ, q1, q2, q3 ): B_A, and q1', q2', q3' from the angular
 * velocity set before; with EulerParameters (or Quaternion) e0, ..., e3, and
 * B.SetEulerParameterODE( A, e0, ..., e3 ) (variant ROT_EULER): B_A from them and their ODEs
 * (language.md 3.2) */
static int rotation_ode_cmd(Eval *ev, Frame *b, Ast *call, int variant, LowerCtx *lc)
{
    Frame *a = cmd_arg_frame(ev, call->args[0], lc);
    if (!a)
        return 0;
    if (!b->w || (b->parent && b->parent != a)) {
        diag_error(call->name_loc, "angular velocity of '%s' in '%s' is not set; use SetAngularVelocity first", b->name, a->name);
        lc->failed = 1;
        return 0;
    }
    Ast *sq = call->args[1];
    if (variant == ROT_EULER || is_euler_word(sq))
        return euler_ode(ev, b, a, call, variant == ROT_EULER ? 1 : 2, lc);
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
        if (!(q[i] = cmd_arg_scalar(ev, call->args[2 + i], call->text, lc)))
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
            return cmd_fail(call->name_loc, lc) != NULL;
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
        cmd_respond_vec(ev, arena_printf("p_%s_%s>", from->name, p->name), v);
    if (vel && point_velocity(p, mech->N, &v))
        cmd_respond_vec(ev, arena_printf("v_%s_%s>", p->name, mech->N->name), v);
    if (acc && point_acceleration(p, mech->N, &v))
        cmd_respond_vec(ev, arena_printf("a_%s_%s>", p->name, mech->N->name), v);
}

static int redefine_warn(Eval *ev, Vec *old, const char *name, Loc loc)
{
    (void)ev;
    if (old && ev->cur && ev->cur->op != ':')
        diag_warning(loc, "'%s' is redefined; use ':=' to redefine on purpose", name);
    return 1;
}

/* the velocity of o in N comes from its chain of positions, from a point fixed in N or one
 * whose velocity is known (no error to report at this Translate) */
static int known_velocity(Point *o)
{
    for (Point *x = o; x; x = x->from) {
        if (x->v || (x->fixed_in && x->fixed_in->newtonian && !x->from))
            return 1;
        if (!x->from)
            return 0;
    }
    return 0;
}

/* the coefficients of r> hold a variable (or t): p_O_P> changes in every frame's basis it is
 * written in (language.md 4.2's warning; a constant vector of another frame's basis, such as a
 * contact point written in a carrier frame's basis, is the material point there at that instant) */
static int position_changes(Eval *ev, Vec *r)
{
    for (int k = 0; k < r->n; k++)
        if (!ex_is_zero(ev_apply_defs(ev, ex_dt(r->t[k].c))))
            return 1;
    return 0;
}

/* r> is written in the basis of B (or of frames welded to B) with constant coefficients: then
 * Dt(r>, N) = Cross(w_B_N>, r>) and its derivative is the two-point acceleration exactly */
static int constant_in(Eval *ev, Vec *r, Frame *b)
{
    Frame *root = frame_weld_root(b);
    for (int k = 0; k < r->n; k++)
        if (frame_weld_root(r->t[k].f) != root)
            return 0;
    return !position_changes(ev, r);
}

static int translate_cmd(Eval *ev, Point *p, Ast *call, const Cmd *c, LowerCtx *lc)
{
    int translate = c->variant == TR_TRANSLATE, setpos = c->variant == TR_SETPOS;
    Point *o = cmd_arg_point(ev, call->args[0], lc);
    Vec *r = cmd_arg_vec(ev, call->args[1], call->text, lc);
    Frame *given = call->nargs == 3 ? cmd_arg_frame(ev, call->args[2], lc) : NULL;
    if (!o || !r || (call->nargs == 3 && !given))
        return 0;
    dims_expect(call->args[1]->loc, val_vector(r), NULL, dims_of(0, 1, 0), c->name, "a position", NULL);
    if (o == p) {
        diag_error(call->args[0]->loc, "a point's position from itself is 0>");
        lc->failed = 1;
        return 0;
    }
    /* positions are a tree of `from` links: P from Q after Q from P would make every walk
     * down the chain (positions, velocities) loop for ever */
    for (Point *x = o; x; x = x->from)
        if (x == p) {
            diag_error(call->args[0]->loc, "positioning '%s' from '%s' would make a cycle", p->name, o->name);
            lc->failed = 1;
            return 0;
        }
    p->from = o;
    p->pos = r;
    p->weld = NULL;
    p->vel_only = 0;
    if (setpos) {
        respond_point(ev, p, o, 1, 0, 0);
        return 1;
    }
    /* the two-point formulas when P and O are welded to one frame B by their declarations, or
     * B is named; otherwise the derivative of r> (language.md 4.2) */
    p->weld = given ? given : point_welded(p, o);
    p->vel_only = !translate;
    if (p->weld && !given && position_changes(ev, r))
        diag_warning(call->args[1]->loc, "'%s' is welded to '%s' but p_%s_%s> changes in '%s'; declare %s without a frame if it moves on %s",
                     p->name, p->weld->name, o->name, p->name, p->weld->name, p->name, p->weld->name);
    /* Translate by a vector fixed in B: both rules give the same velocity and acceleration, and
     * the derivative keeps the forms that scripts printed before the welded rule */
    if (p->weld && translate && constant_in(ev, r, p->weld))
        p->weld = NULL;
    p->translated = 0;
    if (translate && !ev->want_tr && known_velocity(o)) {
        /* Nothing prints the velocity and acceleration now: they are formed when something
         * reads them, from the position (mech/point.c), which costs a chain of n points n^2
         * instead of n^3 (docs/design.md, "Large systems").  The frames of the position (or the
         * frame of the two-point formulas) must have known angular velocities, as below. */
        Vec *w;
        if (p->weld && !frame_w(p->weld, mech->N, &w))
            return cmd_fail(call->name_loc, lc) != NULL;
        for (int k = 0; k < r->n && !p->weld; k++) {
            Frame *x = r->t[k].f;
            while (x && !x->newtonian && x->w)
                x = x->parent;
            if ((!x || !x->newtonian) && !frame_w(r->t[k].f, mech->N, &w))
                return cmd_fail(call->name_loc, lc) != NULL;
        }
        p->v = p->a = NULL;
        p->vc = p->ac = NULL;
        p->v_given = 0;
        p->translated = 1;
        return 1;
    }
    Vec *vo;
    if (!point_velocity(o, mech->N, &vo))
        return cmd_fail(call->args[0]->loc, lc) != NULL;
    Vec *v, *a = NULL;
    if (!point_link_velocity(p, &v) || (translate && !point_link_acceleration(p, &a)))
        return cmd_fail(call->name_loc, lc) != NULL;
    p->v = v;
    p->a = a;
    p->v_given = 0;
    respond_point(ev, p, o, 1, 1, translate);
    return 1;
}

static int set_velocity_cmd(Eval *ev, Point *p, Ast *call, int variant, LowerCtx *lc)
{
    int vel = (variant & KIN_VEL) != 0;
    int acc = (variant & KIN_ACC) != 0;
    if (call->nargs == 3) {
        diag_error(call->name_loc, "'%s with an explicit frame' is not supported by this version of mgc", call->text);
        lc->failed = 1;
        return 0;
    }
    Frame *f = cmd_arg_frame(ev, call->args[0], lc);
    if (!f)
        return 0;
    if (!f->newtonian) {
        diag_error(call->args[0]->loc, "'SetVelocity in a frame other than the Newtonian one' is not supported by this version of mgc");
        lc->failed = 1;
        return 0;
    }
    Val *v = ev_object_value(ev, call->args[1], lc);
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
            return cmd_fail(call->name_loc, lc) != NULL;
        if (vel) {
            if (!point_velocity(o, f, &vo) || !vec_cross(w, r, &c))
                return cmd_fail(call->name_loc, lc) != NULL;
            redefine_warn(ev, p->v || p->translated ? (Vec *)vo : NULL, arena_printf("v_%s_%s>", p->name, f->name), call->name_loc);
            p->v = vec_add(vo, c);
            p->translated = 0;
            p->a = NULL;
            p->v_given = 1;
        }
        if (acc) {
            Vec *ao, *alf, *c1, *wr, *c2;
            if (!point_acceleration(o, f, &ao) || !frame_alf(b, f, &alf) || !vec_cross(alf, r, &c1) ||
                !vec_cross(w, r, &wr) || !vec_cross(w, wr, &c2))
                return cmd_fail(call->name_loc, lc) != NULL;
            p->a = vec_add(vec_add(ao, c1), c2);
            p->v_given = 1;
        }
    } else if (v->kind == V_VECTOR) {
        p->v_given = 1;
        if (vel) {
            redefine_warn(ev, p->v || p->translated ? v->v : NULL, arena_printf("v_%s_%s>", p->name, f->name), call->name_loc);
            p->v = v->v;
            p->translated = 0;
            p->a = NULL;
            if (acc) {
                Vec *d;
                if (!vec_dt(v->v, f, &d))
                    return cmd_fail(call->name_loc, lc) != NULL;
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

/* ---- angular velocities ---- */

/* w_B_A> (vel), alf_B_A> (acc only) or both (vel and acc: alf = Dt(w>, B)) set to w, for A
 * B's parent or a frame above it (language.md 3.2's re-set rule): B.SetAngular*(A, w>) and the
 * assignments w_B_A> = w>, alf_B_A> = alf> of 3.5.  at: where A is written; loc: the statement.
 * redefined: the name to warn about when an angular velocity set before (not by a Rotate) is
 * set again with '=' (0.7), or NULL. */
int cmd_set_angular(Eval *ev, Frame *b, Frame *a, Vec *w, int vel, int acc, Loc at, Loc loc, const char *redefined,
                    LowerCtx *lc)
{
    if (b->fixed_in) {
        diag_error(loc, "'%s' is fixed in '%s'; orient it with SetRotationMatrix* and constant angles", b->name, b->fixed_in->name);
        lc->failed = 1;
        return 0;
    }
    if (b == a) {
        diag_error(at, "angular velocity of '%s' can only be set relative to a frame above it", b->name);
        lc->failed = 1;
        return 0;
    }
    if (redefined && vel && b->w && !b->oriented)
        diag_warning(loc, "'%s' is redefined; use ':=' to redefine on purpose", redefined);
    if (b->parent && b->parent != a) {
        int above = 0;
        for (Frame *x = b->parent; x; x = x->parent)
            above |= x == a;
        if (!above) {
            diag_error(at, "angular velocity of '%s' can only be set relative to a frame above it", b->name);
            lc->failed = 1;
            return 0;
        }
        Frame *p = b->parent;
        if (vel) {
            /* w_B_P = w_B_A - w_P_A */
            Vec *wpa;
            if (!frame_w(p, a, &wpa))
                return cmd_fail(loc, lc) != NULL;
            w = vec_sub(w, wpa);
        } else {
            /* alf_B_P = alf_B_A - alf_P_A - w_P_A x w_B_P */
            Vec *apa, *wpa, *wbp, *c;
            if (!frame_alf(p, a, &apa) || !frame_w(p, a, &wpa) || !frame_w(b, p, &wbp) || !vec_cross(wpa, wbp, &c))
                return cmd_fail(loc, lc) != NULL;
            w = vec_sub(vec_sub(w, apa), c);
        }
    } else if (!b->parent) {
        b->parent = a;         /* an angular velocity without an orientation */
    }
    if (vel) {
        b->w = w;
        b->alf = NULL;
        if (acc) {
            Vec *d;
            if (!vec_dt(w, b, &d))
                return cmd_fail(loc, lc) != NULL;
            b->alf = d;
        }
    } else
        b->alf = w;
    Vec *x;
    if (vel && frame_w(b, a, &x))
        cmd_respond_vec(ev, arena_printf("w_%s_%s>", b->name, a->name), x);
    if (acc && frame_alf(b, a, &x))
        cmd_respond_vec(ev, arena_printf("alf_%s_%s>", b->name, a->name), x);
    return 1;
}

static int angular_cmd(Eval *ev, Frame *b, Ast *call, int variant, LowerCtx *lc)
{
    int vel = (variant & KIN_VEL) != 0, acc = (variant & KIN_ACC) != 0;
    Frame *a = cmd_arg_frame(ev, call->args[0], lc);
    Vec *w = cmd_arg_vec(ev, call->args[1], call->text, lc);
    if (!a || !w)
        return 0;
    return cmd_set_angular(ev, b, a, w, vel, acc, call->args[0]->loc, call->name_loc, NULL, lc);
}

/* ---- the handlers of the rows (bound in cmd_table.c) ---- */

/* Before a definition of a point's position or velocity, or a frame's orientation or angular
 * velocity, changes: the velocities and accelerations that Translate left to be formed on
 * demand are formed now, from the kinematics as they stand, as MotionGenesis forms them at
 * the Translate (whether or not --echo or Save made them be formed at once). */
static void freeze_lazy(void)
{
    for (int i = 0; mech && i < mech->points.n; i++) {
        Point *p = mech->points.v[i];
        Vec *v, *a;
        if (!p->translated || p->v)
            continue;
        int quiet = p->kin_reported;
        p->kin_reported = 1;            /* an error here is the later statement's to report */
        if (point_velocity(p, mech->N, &v) && point_acceleration(p, mech->N, &a)) {
            p->v = v;
            p->a = a;
            p->translated = 0;
        }
        p->kin_reported = quiet;
    }
}

void cmd_kin_freeze(void) { freeze_lazy(); }

Val *cmd_rotate(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    if (r->f->oriented || r->f->w)
        freeze_lazy();
    rotate_cmd(ev, r->f, call, c->variant, lc);
    return NULL;
}

Val *cmd_rotation_ode(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    if (r->f->oriented || r->f->w)
        freeze_lazy();
    rotation_ode_cmd(ev, r->f, call, c->variant, lc);
    return NULL;
}

Val *cmd_translate(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    if (r->p->from || r->p->v || r->p->translated)
        freeze_lazy();
    translate_cmd(ev, r->p, call, c, lc);
    return NULL;
}

Val *cmd_set_velocity(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    freeze_lazy();
    set_velocity_cmd(ev, r->p, call, c->variant, lc);
    return NULL;
}

Val *cmd_angular(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    if (r->f->oriented || r->f->w)
        freeze_lazy();
    angular_cmd(ev, r->f, call, c->variant, lc);
    return NULL;
}
