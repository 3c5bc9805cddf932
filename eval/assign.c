/* eval/assign.c - the assignments (language.md 0.7): `x = expr`, `x := expr`, `x += expr`,
 * `Dyn[2] = expr`, derivatives `x'' = expr`, arrays and matrices as values; vector, dyadic and
 * kinematic names go to cmd_decl.c. */
#include "assign.h"

#include <stdint.h>
#include <string.h>

#include "cmd_decl.h"
#include "ent.h"

static void assign_array(Eval *ev, Stmt *s, Ast *n, Val *v)
{
    Ent *e = ev_lookup_in(ev, n->text, 0);
    if (e && e->kind != E_ARRAY && e->kind != E_FAILED) {
        diag_error(n->loc, "'%s' is already declared (as '%s' at line %d)", n->text, e->name, e->loc.line);
        return;
    }
    if (e && e->kind == E_ARRAY && s->op == '=')
        diag_warning(n->loc, "'%s' is redefined; use ':=' to redefine on purpose", e->name);
    if (!e || e->kind == E_FAILED) {
        if (ev_reserved(ev, n->text, n->loc))
            return;
        e = ev_declare(ev, n->text, n->loc, E_ARRAY);
        if (!e)
            return;
    }
    e->kind = E_ARRAY;
    e->val = v;
    e->def_line[0] = s->line;
    ent_ct_mark(ev, e, e->name, n->loc);
    /* the results of GetDynamicsKane and GetDynamicsLagrange print one line per element,
     * any other array on one line (language.md 0.8) */
    Ast *r = s->rhs;
    const Cmd *from = r->kind == AST_METHOD || r->kind == AST_CALL ? cmd_named(r->text) : NULL;
    unsigned eom = from ? from->flags & (CMD_EOM_KANE | CMD_EOM_LAGRANGE) : 0;
    int per_element = eom != 0;
    e->method = !per_element ? 0 : eom & CMD_EOM_LAGRANGE ? 'L' : 'K';
    e->rec = NULL;
    e->rec_lazy = 0;
    if (e->method && ev->pending_rec && ev->pending_eqs && v->rows == ev->pending_rec->nu) {
        e->rec = ev->pending_rec;
        e->rec_eqs = ev->pending_eqs;
        e->rec_lazy = ev->pending_lazy;
    }
    ev->pending_rec = NULL;
    ev->pending_eqs = NULL;
    ev->pending_lazy = 0;
    if (!per_element) {
        ev_respond(ev, e->name, v);
        return;
    }
    for (int i = 0; i < v->rows; i++)
        ev_respond(ev, arena_printf("%s[%d]", e->name, i + 1), v->el[i]);
}

static void assign_element(Eval *ev, Stmt *s, Ast *lhs)
{
    Ast *n = lhs->a;
    if (n->kind != AST_NAME || n->suffix || lhs->nargs != 1) {
        diag_error(lhs->loc, "'assignment to this element' is not supported by this version of mgc");
        return;
    }
    LowerCtx lc = {0};
    Ex *ix = ev_lower(ev, lhs->args[0], &lc);
    int64_t i;
    if (!ix)
        return;
    if (!ex_is_int(ix, &i) || i < 1 || i > 10000) {
        diag_error(lhs->args[0]->loc, "an index must be a positive integer");
        return;
    }
    Val *v = ev_value(ev, s->rhs, &lc);
    Ent *e = ev_lookup_in(ev, n->text, 0);
    if (!v) {
        if (!e)
            ev_mark_failed(ev, n->text, n->loc);
        else if (e->kind == E_ARRAY) {
            /* the element failed: its uses are not reported again (language.md, "Diagnostics") */
            if (i > e->nfailed_el) {
                unsigned char *f = arena_alloc((size_t)i);
                if (e->nfailed_el)
                    memcpy(f, e->failed_el, (size_t)e->nfailed_el);
                e->failed_el = f;
                e->nfailed_el = (int)i;
            }
            e->failed_el[i - 1] = 1;
        }
        return;
    }
    if (e && e->kind == E_FAILED)
        return;
    if (v->kind != V_SCALAR && v->kind != V_VECTOR) {
        diag_error(s->rhs->loc, "an array element is a scalar or a vector, not %s", val_kind_name(v->kind));
        return;
    }
    if (!e) {
        if (ev_reserved(ev, n->text, n->loc))
            return;
        e = ev_declare(ev, n->text, n->loc, E_ARRAY);
        if (!e)
            return;
        e->val = arena_alloc(sizeof *e->val);
        e->val->kind = V_ARRAY;
    }
    if (e->kind != E_ARRAY) {
        diag_error(n->loc, "'%s' is already declared (as '%s' at line %d)", n->text, e->name, e->loc.line);
        return;
    }
    if (i > e->val->rows) {
        Val **el = arena_alloc((size_t)(i + 1) * sizeof *el);
        if (e->val->rows)
            if (e->val->rows)
                memcpy(el, e->val->el, (size_t)e->val->rows * sizeof *el);
        e->val->el = el;
        e->val->rows = (int)i;
    } else if (e->val->el[i - 1] && s->op == '=')
        diag_warning(n->loc, "'%s[%d]' is redefined; use ':=' to redefine on purpose", e->name, (int)i);
    e->val->el[i - 1] = v;
    if (ev->ct_srcs.n)
        ent_ct_mark(ev, e, e->name, n->loc);
    ev_respond(ev, arena_printf("%s[%d]", e->name, (int)i), v);
}

/* x += e, Zero[1] *= e (0.7): x := x + (e).  Returns the statement to run, or NULL after the
 * error for a name or element without a value. */
static Stmt *compound_assign(Eval *ev, Stmt *s)
{
    Ast *lhs = s->lhs;
    Ast *n = lhs->kind == AST_INDEX ? lhs->a : lhs;
    Ent *e = n->kind != AST_NAME ? NULL
             : ev_lookup_in(ev, n->suffix ? arena_printf("%s%s", n->text, n->suffix == 1 ? ">" : ">>") : n->text, 0);
    int ok = 0;
    if (e && lhs->kind == AST_INDEX && e->kind == E_ARRAY && lhs->nargs == 1) {
        LowerCtx lc = {0};
        Ex *ix = ev_lower(ev, lhs->args[0], &lc);
        int64_t i;
        if (!ix)
            return NULL;
        ok = ex_is_int(ix, &i) && i >= 1 && i <= e->val->rows && e->val->el[i - 1];
    } else if (e && lhs->kind != AST_INDEX) {
        ok = e->kind == E_NAME || e->kind == E_VEC || e->kind == E_DYAD;
    }
    if (e && e->kind == E_FAILED)
        return NULL;
    if (!ok) {
        diag_error(lhs->loc, "'%s' has no value to update; assign it first", ast_source_text(lhs->loc));
        return NULL;
    }
    Stmt *t = arena_alloc(sizeof *t);
    *t = *s;
    t->rhs = ast_bin(s->op, lhs, s->rhs);
    t->rhs->loc = s->rhs->loc;
    t->op = ':';
    return t;
}

void ev_assign(Eval *ev, Stmt *s)
{
    int compound = s->op != '=' && s->op != ':';
    if (compound && !(s = compound_assign(ev, s)))
        return;
    Ast *lhs = s->lhs;
    if (lhs->kind == AST_INDEX) {
        assign_element(ev, s, lhs);
        return;
    }
    if (lhs->kind == AST_NAME && lhs->suffix) {
        int handled = 0;
        ev_assign_mech(ev, s, lhs, &handled);
        return;
    }
    int marks = 0;
    Ast *n = lhs;
    if (n->kind == AST_MARK) {
        marks = n->marks;
        n = n->a;
    }
    if (n->kind != AST_NAME) {
        diag_error(lhs->loc, "the left side of '=' must be a name");
        return;
    }
    if (!marks && mech && strchr(n->text, '_')) {
        int handled = 0;
        ev_assign_mech(ev, s, lhs, &handled);
        if (handled)
            return;
    }
    if (!marks) {
        Ent *old = ev_lookup_in(ev, n->text, 0);
        if (!old || old->kind == E_ARRAY || old->kind == E_FAILED) {
            LowerCtx lc = {0};
            Val *v = ev_value(ev, s->rhs, &lc);
            if (!v) {
                if (!old)
                    ev_mark_failed(ev, n->text, n->loc);
                return;
            }
            /* an assigned name takes the type of its expression (language.md 0.7): an array,
             * or a matrix (0.9), kept as an E_ARRAY whose value is the matrix */
            if (v->kind == V_MATRIX && v->cols > 1) {
                assign_array(ev, s, n, v);
                return;
            }
            if (v->kind == V_ARRAY || (v->kind == V_MATRIX && v->cols == 1)) {
                if (v->kind == V_MATRIX) {
                    v->kind = V_ARRAY;
                    v->cols = 0;
                }
                assign_array(ev, s, n, v);
                return;
            }
            if (v->kind != V_SCALAR) {
                diag_error(s->op_loc, "cannot assign %s to the scalar name '%s'%s", val_kind_name(v->kind), n->text,
                           v->kind == V_VECTOR ? arena_printf("; write '%s>'", n->text) : "");
                if (!old)
                    ev_mark_failed(ev, n->text, n->loc);
                return;
            }
            if (old && old->kind == E_FAILED)
                return;
            if (old) {
                diag_error(n->loc, "'%s' is already declared (as '%s' at line %d)", n->text, old->name, old->loc.line);
                return;
            }
            if (ev_reserved(ev, n->text, n->loc))
                return;
            Ent *e = ev_declare(ev, n->text, n->loc, E_NAME);
            if (e)
                ent_define(ev, e, 0, v->s, s, s->op, n->loc);
            return;
        }
    }
    if (ev_reserved(ev, n->text, n->loc))
        return;
    Ent *e = ev_lookup_in(ev, n->text, 0);
    LowerCtx lc = {0};
    Ex *v = ev_lower(ev, s->rhs, &lc);
    if (!v) {
        if (!e)
            ev_mark_failed(ev, n->text, n->loc);
        return;
    }
    if (compound && e && e->kind == E_NAME)
        v = ev_subst_one(v, e->d[0], e->def[0]);        /* x += e: the x of the right side is its value */
    if (e && e->kind == E_FAILED)
        return;
    if (!e) {
        if (marks) {
            diag_error(n->loc, "'%s' is not declared", n->text);
            return;
        }
        e = ev_declare(ev, n->text, n->loc, E_NAME);
        ent_define(ev, e, 0, v, s, s->op, n->loc);
        return;
    }
    switch (e->kind) {
    case E_NAME:
        if (marks) {
            diag_error(lhs->loc, "'%s' is an assigned quantity; its derivatives follow from its definition", e->name);
            return;
        }
        ent_define(ev, e, 0, v, s, s->op, n->loc);
        return;
    case E_CONST:
        if (marks) {
            diag_error(lhs->loc, "'%s' is a constant; it has no time derivative", e->name);
            return;
        }
        ent_define(ev, e, 0, v, s, s->op, n->loc);         /* the constant becomes an assigned name */
        return;
    case E_VAR:
    case E_SPEC:
        if (marks > e->order) {
            char q[MAX_ORDER + 2];
            int k = marks <= MAX_ORDER ? marks : MAX_ORDER;
            memset(q, '\'', (size_t)k);
            q[k] = 0;
            diag_error(lhs->loc, "'%s%s' is not declared; declare Variable %s%s", e->name, q, e->name, q);
            return;
        }
        dims_def(s->op_loc, e, marks, val_scalar(v));
        ent_define(ev, e, marks, v, s, s->op, n->loc);
        return;
    case E_FRAME: case E_POINT: case E_ARRAY: case E_VEC: case E_DYAD:
        diag_error(n->loc, "'%s' is already declared (as '%s' at line %d)", n->text, e->name, e->loc.line);
        return;
    case E_FAILED:
        return;
    }
}
