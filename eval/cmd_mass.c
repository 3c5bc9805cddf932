/* eval/cmd_mass.c - mass and inertia (language.md 2): SetMass, SetInertia,
 * SetMassInertia and their name = value arguments. */
#include "cmd_mass.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>


/* J = 0.25*mWheel*R^2 as a mass or inertia argument: an expression constant (language.md 2, 1.3) */
static Ex *expression_constant(Eval *ev, Ast *n, Ex *v, AstUnit *unit, LowerCtx *lc)
{
    if (unit) {
        diag_error(unit->loc, "a unit may only follow a numeric value");
        lc->failed = 1;
        return NULL;
    }
    Ent *e = ev_lookup_in(ev, n->text, 0);
    if (e && e->kind != E_CONST) {
        diag_error(n->loc, "'%s' is already declared (as '%s' at line %d)", n->text, e->name, e->loc.line);
        lc->failed = 1;
        return NULL;
    }
    if (e && (e->has_value || (e->cdef && e->cdef != v)))
        diag_warning(n->loc, "'%s' is redefined (first given at line %d)", e->name, e->loc.line);
    if (!e)
        e = ev_declare(ev, n->text, n->loc, E_CONST);
    if (!e) {
        lc->failed = 1;
        return NULL;
    }
    if (ex_depends_on(v, e->d[0])) {
        diag_error(n->loc, "'%s' is defined by itself", e->name);
        lc->failed = 1;
        return NULL;
    }
    if (e->has_value || (e->cdef && e->cdef != v))
        tr_redefined(ev, e->d[0]);
    e->has_value = 0;
    e->cdef = v;
    return ex_sym(e->d[0]);
}

/* a mass or inertia argument: name = value [unit], name = expression (an expression
 * constant), a bare name (declared if new), or an expression */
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
        if (!ev_literal(v))
            return expression_constant(ev, n, v, unit, lc);
        if (!ev_numeric(ev, v, &x, NULL)) {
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
        Ent *e = ev_lookup_in(ev, n->text, 0);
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
        if ((e->has_value && e->value != x * f) || e->cdef)
            tr_redefined(ev, e->d[0]);
        e->has_value = 1;
        e->value = x * f;
        if (unit) {
            e->dim_known = 1;
            e->dim = u.dim;
        }
        return ex_sym(e->d[0]);
    }
    if (a->kind == AST_NAME && !a->suffix && !ev_lookup_in(ev, a->text, 0) && ev_predefined(a->text) != PRE_PI &&
        ev_predefined(a->text) != PRE_T) {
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
    if (r->kind == V_POINT && !r->p->particle) {
        diag_error(call->a->loc, "'%s' is a point; SetMass needs a particle or a rigid body", r->p->name);
        lc->failed = 1;
        return 0;
    }
    if (r->kind != V_POINT && !(r->kind == V_FRAME && r->f->body)) {
        diag_error(call->a->loc, "'%s' is %s; SetMass needs a particle or a rigid body", cmd_val_name(r, call->a), cmd_object_desc(r));
        lc->failed = 1;
        return 0;
    }
    Ex *m = mass_arg(ev, call->args[0], lc);
    if (r->kind == V_POINT)             /* a failed SetMass: Bob's mass is failed, not Bob (Diagnostics) */
        r->p->mass_failed = !m;
    else
        r->f->mass_failed = !m;
    if (!m)
        return 0;
    if (m->kind == EX_NUM && num_sign(m->u.num) < 0)
        diag_warning(call->args[0]->loc, "the mass is negative");
    dims_expect(call->args[0]->loc, val_scalar(m), NULL, dims_of(1, 0, 0), "SetMass", "a mass", NULL);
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
        diag_error(call->a->loc, "'%s' is %s; %s needs a rigid body", cmd_val_name(r, call->a), cmd_object_desc(r), call->text);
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
        b->mass_failed = !m;
        if (!m)
            return 0;
        dims_expect(call->args[k - 1]->loc, val_scalar(m), NULL, dims_of(1, 0, 0), "SetMassInertia", "a mass", NULL);
        b->mass = m;
    }
    /* optional point, then optional frame */
    Point *about = b->cm;
    Frame *in = b;
    if (k < call->nargs && call->args[k]->kind == AST_NAME && !call->args[k]->suffix) {
        Ent *e = ev_lookup_in(ev, call->args[k]->text, 1);
        if (e && e->kind == E_POINT) {
            about = e->point;
            k++;
        }
    }
    if (k < call->nargs && call->args[k]->kind == AST_NAME && !call->args[k]->suffix) {
        Ent *e = ev_lookup_in(ev, call->args[k]->text, 1);
        if (e && e->kind == E_FRAME) {
            in = e->frame;
            k++;
        }
    }
    int n = call->nargs - k;
    Dyad *I = NULL;
    if (n == 1) {
        Val *v = cmd_arg(ev, call->args[k], lc);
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
        for (int i = 0; i < n; i++) {
            Ast *mi = call->args[k + i];     /* a moment written with its unit: 1 kg*m^2 */
            m[i] = mi->kind == AST_UNIT ? cmd_unit_arg(ev, mi, dims_of(1, 2, 0), with_mass ? "SetMassInertia" : "SetInertia",
                                                       "a moment of inertia", lc)
                                        : mass_arg(ev, mi, lc);
            if (!m[i])
                return 0;
            if (mi->kind != AST_UNIT)
                dims_expect(mi->loc, val_scalar(m[i]), NULL, dims_of(1, 2, 0), with_mass ? "SetMassInertia" : "SetInertia",
                            "a moment of inertia", NULL);
        }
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
            if (!b->mass_failed)
                diag_error(call->name_loc, "'%s' has no mass; use %s.SetMass(...) first", b->name, b->name);
            b->mass_failed = 1;         /* reported once */
            lc->failed = 1;
            return 0;
        }
        if (!point_position(about, b->cm, &rr) || !vec_dot(rr, rr, &rdot))
            return cmd_fail(call->name_loc, lc) != NULL;
        Dyad *shift = dyad_add(dyad_scale(dyad_unit(), rdot), dyad_scale(dyad_outer(rr, rr), ex_int(-1)));
        I = dyad_add(I, dyad_scale(shift, ex_neg(b->mass)));
    }
    b->inertia = I;
    return 1;
}

Val *cmd_set_mass(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    (void)c;
    set_mass_cmd(ev, r, call, lc);
    return NULL;
}

Val *cmd_set_inertia(Eval *ev, Val *r, Ast *call, const Cmd *c, LowerCtx *lc)
{
    set_inertia_cmd(ev, r, call, c->variant, lc);
    return NULL;
}
