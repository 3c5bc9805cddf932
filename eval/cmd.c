/* eval/cmd.c - the helpers that the command families share (cmd.h): arguments by kind,
 * mech/'s failures, responses, the sets of the getters. */
#include "cmd.h"

#include <stdio.h>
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
    if (tr_responding(ev)) {
        ZpLine *l = zp_line();
        vec_to_zline(l, v);
        tr_respond(ev, name, l);
    }
}

void cmd_respond_ex(Eval *ev, const char *name, Ex *e)
{
    if (tr_responding(ev)) {
        ZpLine *l = zp_line();
        zp_value(l, e);
        tr_respond(ev, name, l);
    }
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

unsigned cmd_receiver_class(const Val *r)
{
    if (r->kind == V_FRAME)
        return r->f->body ? RV_BODY : RV_FRAME;
    if (r->kind == V_POINT)
        return r->p->particle ? RV_PARTICLE : RV_POINT;
    return r->kind == V_SET ? RV_SYSTEM : 0;
}



ObjSet *cmd_as_set(Val *r, Ast *recv, const char *what, LowerCtx *lc)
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
    const char *n = r->kind == V_VECTOR ? arena_printf("%s", ast_source_text(recv->loc)) : cmd_val_name(r, recv);
    const char *kind = r->kind == V_POINT ? "a point" : r->kind == V_FRAME ? "a frame" : val_kind_name(r->kind);
    if (what)
        diag_error(recv->loc, "'%s' is %s; it has no mass, so no %s", n, kind, what);
    else
        diag_error(recv->loc, "'%s' is %s; it has no mass", n, kind);
    lc->failed = 1;
    return NULL;
}

int cmd_arity_error(const char *name, int want, int got, Loc loc)
{
    diag_error(loc, "%s expects %d argument%s, got %d", name, want, want == 1 ? "" : "s", got);
    return 0;
}
