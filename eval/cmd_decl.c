/* eval/cmd_decl.c - declarations of frames, points, particles and bodies
 * (language.md 1), and assignments to kinematic, force and vector names. */
#include "cmd_decl.h"

#include "cmd_kin.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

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
    cmd_ensure_mech(ev);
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
            Frame *in = cmd_arg_frame(ev, t->args[0], &lc);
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
            if (t->nargs == 1 && !(in = cmd_arg_frame(ev, t->args[0], &lc))) {
                if (!ev_lookup(ev, name))        /* P is a failed name: its uses are not reported */
                    ev_declare(ev, name, loc, E_FAILED);
                return NULL;
            }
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


/* ---- assignments to kinematic, force and vector names ---- */

static Ent *obj_ent(Eval *ev, const char *name)
{
    return ev_lookup_in(ev, name, 1);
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
    cmd_ensure_mech(ev);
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
    if (!v) {
        /* H> = (a failed expression): H> is a failed name, its later uses are not reported */
        const char *full = arena_printf("%s%s", name, lhs->suffix == 1 ? ">" : ">>");
        if (!strchr(name, '_') && !ev_lookup(ev, full))
            ev_declare(ev, full, lhs->loc, E_FAILED);
        return 0;
    }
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
                torque_replaced(on, from);      /* statics cannot tell its dampers apart any more */
                cmd_respond_vec(ev, full, frame_torque(on, from));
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
                force_replaced(on, from);
                cmd_respond_vec(ev, full, point_force(on, from));
            }
            return 1;
        }
        if (two) {
            cmd_kin_freeze();       /* a position, velocity or angular velocity changes */
            if (name_eq(prefix, "p") && x->kind == E_POINT && y->kind == E_POINT) {
                if (y->point->pos && y->point->from == x->point && redef)
                    diag_warning(lhs->loc, "'%s' is redefined; use ':=' to redefine on purpose", full);
                for (Point *z = x->point; z; z = z->from)
                    if (z == y->point) {    /* from-links are a tree (cmd_kin.c translate_cmd) */
                        diag_error(lhs->loc, "positioning '%s' from '%s' would make a cycle", y->name, x->name);
                        return 0;
                    }
                y->point->from = x->point;
                y->point->pos = v->v;
                y->point->weld = NULL;          /* a position alone (4.4) */
                y->point->vel_only = 0;
                cmd_respond_vec(ev, full, v->v);
                return 1;
            }
            if ((name_eq(prefix, "v") || name_eq(prefix, "a")) && x->kind == E_POINT && y->kind == E_FRAME) {
                if (!y->frame->newtonian) {
                    diag_error(lhs->loc, "'%s' can only be set in the Newtonian frame", full);
                    return 0;
                }
                int vel = name_eq(prefix, "v");
                x->point->v_given = 1;
                if ((vel ? x->point->v : x->point->a) && redef)
                    diag_warning(lhs->loc, "'%s' is redefined; use ':=' to redefine on purpose", full);
                if (vel) {
                    x->point->v = v->v;
                    x->point->a = NULL;
                } else
                    x->point->a = v->v;
                cmd_respond_vec(ev, full, v->v);
                return 1;
            }
            if ((name_eq(prefix, "w") || name_eq(prefix, "alf")) && x->kind == E_FRAME && y->kind == E_FRAME) {
                /* B.SetAngularVelocity(A, ...) or B.SetAngularAcceleration(A, ...) (3.5) */
                int vel = name_eq(prefix, "w");
                return cmd_set_angular(ev, x->frame, y->frame, v->v, vel, !vel, lhs->loc, lhs->loc, redef ? full : NULL, &lc);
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
