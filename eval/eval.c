/* eval/eval.c - runs the statements in order: declarations, assignments,
 * Solve, Input/Output lists, Save; the symbol table. */
#include "cmd.h"

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- symbol table ---- */

/* the two namespaces of language.md 0.2: objects (frames, bodies, particles, points) and
 * quantities (everything else), each case-insensitive; a name may be declared once in each */
int ev_is_object_kind(EntKind k) { return k == E_FRAME || k == E_POINT; }

Ent *ev_lookup_in(Eval *ev, const char *name, int objects)
{
    if (!ev->tabcap)
        return NULL;
    for (size_t j = hash_name(name) & (ev->tabcap - 1); ev->tab[j]; j = (j + 1) & (ev->tabcap - 1))
        if (name_eq(ev->tab[j]->name, name) && ev_is_object_kind(ev->tab[j]->kind) == objects)
            return ev->tab[j];
    return NULL;
}

/* a name where a quantity is meant; an object of that name when there is no quantity (the
 * caller then says "'G' is a point; a scalar is expected here") */
Ent *ev_lookup(Eval *ev, const char *name)
{
    Ent *e = ev_lookup_in(ev, name, 0);
    return e ? e : ev_lookup_in(ev, name, 1);
}

/* a name where an object is meant: before '.', an object argument, the object part of Bx>
 * and w_B_N>; a quantity of that name when there is no object */
Ent *ev_lookup_obj(Eval *ev, const char *name)
{
    Ent *e = ev_lookup_in(ev, name, 1);
    return e ? e : ev_lookup_in(ev, name, 0);
}

static void tab_insert(Eval *ev, Ent *e)
{
    if (2 * (ev->tabn + 1) > ev->tabcap) {
        size_t cap = ev->tabcap ? 2 * ev->tabcap : 256;
        Ent **t = arena_alloc(cap * sizeof *t);
        for (size_t i = 0; i < ev->tabcap; i++)
            if (ev->tab[i]) {
                size_t j = hash_name(ev->tab[i]->name) & (cap - 1);
                while (t[j])
                    j = (j + 1) & (cap - 1);
                t[j] = ev->tab[i];
            }
        ev->tab = t;
        ev->tabcap = cap;
    }
    size_t j = hash_name(e->name) & (ev->tabcap - 1);
    while (ev->tab[j])
        j = (j + 1) & (ev->tabcap - 1);
    ev->tab[j] = e;
    ev->tabn++;
}

/* the predefined names of language.md 0.10 (the PREDEFINED rows of base/command_list.h):
 * PRE_*, or PRE_NONE */
int ev_predefined(const char *name)
{
    const Cmd *c = cmd_find(name, CK_NAME);
    return c ? c->variant : PRE_NONE;
}

/* reserved: a keyword, a predefined name among quantities, and System and Newtonian among
 * objects too (0.3: RigidFrame T is valid) */
int ev_reserved_in(Eval *ev, const char *name, Loc loc, int objects)
{
    (void)ev;
    const Cmd *pre = cmd_find(name, CK_NAME);
    int bad = kw_lookup(name) != KW_NONE || (pre && (!objects || (pre->flags & CMD_BOTH)));
    if (bad) {
        const char *spelt = pre ? pre->name : name;
        if (kw_lookup(name) != KW_NONE)
            spelt = kw_name(kw_lookup(name));
        diag_error(loc, "'%s' is a reserved name", spelt);
        return 1;
    }
    return 0;
}

int ev_reserved(Eval *ev, const char *name, Loc loc) { return ev_reserved_in(ev, name, loc, 0); }

/* A new entity; reports a clash with an existing one (and returns NULL). */
Ent *ev_declare(Eval *ev, const char *name, Loc loc, EntKind kind)
{
    int objects = ev_is_object_kind(kind);
    if (ev_reserved_in(ev, name, loc, objects))
        return NULL;
    Ent *old = ev_lookup_in(ev, name, objects);
    if (old) {
        if (old->kind == E_FAILED) {
            old->kind = kind;
            old->loc = loc;
            if (kind != E_FAILED && !old->d[0]) {       /* a failed name declared now needs its symbol */
                SymKind sk = kind == E_CONST ? SYM_CONST : kind == E_NAME ? SYM_NAME : kind == E_SPEC ? SYM_SPEC : SYM_VAR;
                old->name = arena_strdup(name);
                old->d[0] = sym_new(name, sk, 0, NULL);
                old->d[0]->user = old;
            }
            return old;
        }
        if (old->created)
            diag_error(loc, "'%s' is a reserved name", old->name);
        else
            diag_error(loc, "'%s' is already declared (as '%s' at line %d)", name, old->name, old->loc.line);
        return NULL;
    }
    Ent *e = arena_alloc(sizeof *e);
    e->kind = kind;
    e->imp_order = -1;
    e->name = arena_strdup(name);
    e->loc = loc;
    if (kind != E_FAILED) {
        SymKind sk = kind == E_CONST ? SYM_CONST : kind == E_NAME ? SYM_NAME : kind == E_SPEC ? SYM_SPEC : SYM_VAR;
        e->d[0] = sym_new(name, sk, 0, NULL);
        e->d[0]->user = e;
    }
    tab_insert(ev, e);
    vec_push(&ev->ents, e);
    return e;
}

/* mark a name that a failed statement would have defined */
static void mark_failed(Eval *ev, const char *name, Loc loc)
{
    if (!ev_lookup_in(ev, name, 0)) {
        Ent *e = ev_declare(ev, name, loc, E_FAILED);
        (void)e;
    }
}

static Sym *deriv_hook(Sym *s)
{
    Ent *e = s->user;
    if (!e || s->order >= MAX_ORDER)
        return NULL;
    return ev_deriv_sym(e, s->order + 1);
}

/* ---- units ---- */

int ev_unit(Eval *ev, AstUnit *u, UnitValue *out)
{
    (void)ev;
    switch (u->kind) {
    case UN_NAME: {
        if (unit_lookup(u->name, out))
            return 1;
        char msg[256];
        diag_error(u->loc, "%s", unit_unknown_message(u->name, msg, sizeof msg));
        return 0;
    }
    case UN_ONE:
        if (strcmp(u->name, "1") != 0) {
            diag_error(u->loc, "a unit must start with a unit name or 1");
            return 0;
        }
        return unit_parse("1", out, NULL, 0);
    case UN_MUL:
    case UN_DIV: {
        UnitValue a, b;
        if (!ev_unit(ev, u->a, &a) || !ev_unit(ev, u->b, &b))
            return 0;
        *out = u->kind == UN_MUL ? unit_mul(a, b) : unit_div(a, b);
        return 1;
    }
    case UN_POW: {
        UnitValue a;
        if (!ev_unit(ev, u->a, &a))
            return 0;
        if (u->den <= 0 || u->den > 1000 || u->num < -1000 || u->num > 1000) {
            diag_error(u->loc, "malformed unit exponent");
            return 0;
        }
        *out = unit_pow(a, u->num, u->den);
        return 1;
    }
    }
    unreachable();
}

/* ---- responses ---- */

static const char *marks_name(Ent *e, int k)
{
    return ev_deriv_sym(e, k)->name;
}

static void respond(Eval *ev, const char *name, Ex *value)
{
    if (ev->want_tr)            /* no text for a transcript nobody reads */
        tr_response(ev, name, ex_to_text(value));
}

/* ---- declarations ---- */

/* the name and marks of a declaration target: NAME, NAME'', RANGE, RANGE'' */
typedef struct Target { Ast *name; Ast *range; int marks; } Target;

static int decl_target(Ast *a, Target *t)
{
    t->marks = 0;
    t->range = NULL;
    if (a->kind == AST_MARK) {
        t->marks = a->marks;
        a = a->a;
    }
    if (a->kind == AST_RANGE) {
        t->range = a;
        a = a->a;
    }
    t->name = a;
    return a->kind == AST_NAME && a->suffix == 0;
}

/* the names a range declares: q{1:3} -> q1 q2 q3 */
static int range_names(Ast *r, const char *base, char ***out)
{
    if (r->nargs != 2) {
        diag_error(r->loc, "'two-dimensional range' is not supported by this version of mgc");
        return -1;
    }
    double lo = r->args[0]->num, hi = r->args[1]->num;
    if (lo != floor(lo) || hi != floor(hi) || lo < 0 || hi < lo) {
        diag_error(r->loc, "a range needs integer bounds with the first no larger than the second");
        return -1;
    }
    if (hi - lo + 1 > 10000) {
        diag_error(r->loc, "range too large");
        return -1;
    }
    int n = (int)(hi - lo + 1);
    char **v = arena_alloc((size_t)n * sizeof *v);
    for (int i = 0; i < n; i++)
        v[i] = arena_printf("%s%d", base, (int)lo + i);
    *out = v;
    return n;
}

static void define_deriv(Eval *ev, Ent *e, int k, Ex *value, Stmt *s, int op, Loc loc)
{
    /* x^(k) may not depend on x^(j), j >= k: they are found from its definition */
    for (int j = k; j <= MAX_ORDER; j++)
        if (e->d[j] && ex_depends_on(value, e->d[j])) {
            diag_error(s->kind == ST_ASSIGN ? s->rhs->loc : loc, "'%s' is defined in terms of itself",
                       marks_name(e, k));
            return;
        }
    if (e->def[k] && op == '=')
        diag_warning(loc, "'%s' is redefined; use ':=' to redefine on purpose", marks_name(e, k));
    e->def[k] = value;
    e->def_line[k] = s->line;
    e->def_text[k] = ast_source_raw(s->loc);
    ex_defs_changed();
    respond(ev, marks_name(e, k), value);
}

static void declare_constant(Eval *ev, AstItem *it)
{
    Target t;
    if (!decl_target(it->target, &t) || t.marks) {
        if (t.marks && t.name->kind == AST_NAME)
            diag_error(it->target->loc, "'%s' is a constant; it has no time derivative", t.name->text);
        else
            diag_error(it->target->loc, t.marks ? "a constant has no time derivative" : "a constant needs a name");
        return;
    }
    if (t.range) {
        char **names;
        int n = range_names(t.range, t.name->text, &names);
        if (it->value)          /* k1, k2 are failed names: their later uses are not reported */
            diag_error(it->eq_loc, "a range of constants cannot be given a value");
        for (int i = 0; i < n; i++) {
            if (it->value) {
                mark_failed(ev, names[i], t.name->loc);
                continue;
            }
            Ent *e = ev_declare(ev, names[i], t.name->loc, E_CONST);
            if (e)
                e->sign = it->sign;
        }
        return;
    }
    LowerCtx lc = {0};
    Ex *v = NULL;
    if (it->value) {
        v = ev_lower(ev, it->value, &lc);
        if (!v) {
            mark_failed(ev, t.name->text, t.name->loc);
            return;
        }
    }
    Ent *e = ev_declare(ev, t.name->text, t.name->loc, E_CONST);
    if (e)
        e->sign = it->sign;
    if (!e || !v)
        return;
    if (ev_literal(v)) {
        double x;
        ev_numeric(ev, v, &x, NULL);
        double f = 1;
        if (it->unit) {
            UnitValue u;
            if (!ev_unit(ev, it->unit, &u))
                return;
            f = u.factor;
            e->dim_known = 1;
            e->dim = u.dim;
            e->in_unit = ast_source_text(it->unit->loc);
            e->in_factor = f;
        }
        if (!isfinite(x)) {
            diag_error(it->value->loc, "number out of range");
            return;
        }
        if (!ev_sign_ok(e, x))
            diag_error(it->value->loc, "'%s' must not be %s", e->name, e->sign == '+' ? "negative" : "positive");
        e->has_value = 1;
        e->value = x * f;
    } else {
        if (it->unit) {
            diag_error(it->unit->loc, "a unit may only follow a numeric value");
            return;
        }
        e->cdef = v;
        respond(ev, e->name, v);
    }
}

static void declare_variable(Eval *ev, AstItem *it, EntKind kind, Stmt *s)
{
    Target t;
    if (!decl_target(it->target, &t)) {
        diag_error(it->target->loc, "a %s needs a name", kind == E_VAR ? "variable" : "specified quantity");
        return;
    }
    if (it->unit) {
        diag_error(it->unit->loc, "a unit may only follow a numeric value");
        return;
    }
    if (t.marks > MAX_ORDER) {
        diag_error(t.name->loc, "expression too large");
        return;
    }
    if (t.range) {
        if (it->value) {
            diag_error(it->eq_loc, "a range of variables cannot be given a definition");
            return;
        }
        char **names;
        int n = range_names(t.range, t.name->text, &names);
        for (int i = 0; i < n; i++) {
            Ent *e = ev_declare(ev, names[i], t.name->loc, kind);
            if (e)
                e->order = t.marks;
        }
        return;
    }
    Ent *e = ev_declare(ev, t.name->text, t.name->loc, kind);
    if (!e)
        return;
    e->order = t.marks;
    if (it->value) {
        LowerCtx lc = {0};
        Ex *v = ev_lower(ev, it->value, &lc);
        if (v)
            define_deriv(ev, e, kind == E_SPEC ? 0 : t.marks, v, s, '=', it->value->loc);
    }
}

static void output_list(Eval *ev, Stmt *s, int plot)
{
    int bad = 0;
    for (int i = 0; i < s->nitems; i++) {
        AstItem *it = s->items[i];
        if (it->value) {
            const char *name = it->target->kind == AST_NAME ? it->target->text : ast_source_text(it->target->loc);
            diag_error(it->eq_loc, "'=' is not allowed in an Output list; define '%s' in its own statement first", name);
            if (it->target->kind == AST_NAME)
                mark_failed(ev, it->target->text, it->target->loc);
            bad = 1;
        }
    }
    if (bad)
        return;
    OutList *o = arena_alloc(sizeof *o);
    o->stmt = s;
    o->plot = plot;
    vec_push(&ev->outlists, o);
}

static void input_list(Eval *ev, Stmt *s)
{
    for (int i = 0; i < s->nitems; i++) {
        AstItem *it = s->items[i];
        Ast *t = it->target;
        Ast *n = t->kind == AST_MARK ? t->a : t;
        if (n->kind != AST_NAME || n->suffix || !it->value) {
            diag_error(it->loc, "Input expects name = value");
            continue;
        }
        if (name_eq(n->text, "tFinal")) {
            ev->saw_tfinal = 1;
            ev->tfinal_loc = it->loc;
        }
        /* the time parameters are times (language.md 9.6): `tFinal expects a time (s), not m` */
        static const char *const tpar[] = {"tInitial", "tFinal", "tStep", "integStp"};
        UnitValue u;
        for (int k = 0; k < 4; k++)
            if (name_eq(n->text, tpar[k]) && it->unit && unit_parse(ast_source_raw(it->unit->loc), &u, NULL, 0))
                dims_expect(it->unit->loc, NULL, &u.dim, udim_base(UD_T), tpar[k], "a time", NULL);
        InputItem *in = arena_alloc(sizeof *in);
        in->item = it;
        in->stmt = s;
        vec_push(&ev->inputs, in);
    }
}

static int is_kg_m_s(const char *name, const char *want)
{
    UnitValue u, w;
    if (!unit_lookup(name, &u) || !unit_lookup(want, &w))
        return 0;
    return u.factor == 1 && udim_eq(u.dim, w.dim);
}

static void unit_system(Eval *ev, Stmt *s)
{
    (void)ev;
    static const char *const want[3] = {"kg", "m", "s"};
    int ok = s->nitems == 3;
    for (int i = 0; ok && i < 3; i++) {
        Ast *t = s->items[i]->target;
        ok = t->kind == AST_NAME && !s->items[i]->value && !s->items[i]->unit && is_kg_m_s(t->text, want[i]);
    }
    if (!ok)
        diag_error(s->kw_loc, "only the kg, m, s unit system is supported");
}

/* SetUnitSystem( kg, meter, sec ): the call form of the statement (9.4) */
void stmt_unit_system_call(Eval *ev, Stmt *s, Ast *a, const Cmd *c)
{
    (void)s;
    (void)c;
    static const char *const want[3] = {"kg", "m", "s"};
    int ok = a->nargs == 3;
    for (int i = 0; ok && i < 3; i++) {
        Ast *t = a->args[i];
        ok = t->kind == AST_NAME && !t->suffix && is_kg_m_s(t->text, want[i]);
    }
    (void)ev;
    if (!ok)
        diag_error(a->name_loc, "only the kg, m, s unit system is supported");
}

int ev_sign_ok(const Ent *e, double x)
{
    return !(e->sign == '+' && x < 0) && !(e->sign == '-' && x > 0);
}

/* the handlers of the statement keywords (the KEYWORD rows of base/command_list.h) */
void stmt_constants(Eval *ev, Stmt *s, Ast *call, const Cmd *c)
{
    (void)call;
    (void)c;
    for (int i = 0; i < s->nitems; i++)
        declare_constant(ev, s->items[i]);
}

void stmt_variables(Eval *ev, Stmt *s, Ast *call, const Cmd *c)
{
    (void)call;
    (void)c;
    for (int i = 0; i < s->nitems; i++)
        declare_variable(ev, s->items[i], E_VAR, s);
}

void stmt_specified(Eval *ev, Stmt *s, Ast *call, const Cmd *c)
{
    (void)call;
    (void)c;
    for (int i = 0; i < s->nitems; i++)
        declare_variable(ev, s->items[i], E_SPEC, s);
}

void stmt_inputs(Eval *ev, Stmt *s, Ast *call, const Cmd *c)
{
    (void)call;
    (void)c;
    input_list(ev, s);
}

void stmt_outputs(Eval *ev, Stmt *s, Ast *call, const Cmd *c)
{
    (void)call;
    (void)c;
    output_list(ev, s, 0);
}

void stmt_output_plots(Eval *ev, Stmt *s, Ast *call, const Cmd *c)
{
    (void)call;
    (void)c;
    output_list(ev, s, 1);
}

void stmt_unit_system(Eval *ev, Stmt *s, Ast *call, const Cmd *c)
{
    (void)call;
    (void)c;
    unit_system(ev, s);
}

/* NewtonianFrame, RigidFrame, RigidBody, Particle, Point and their plurals (cmd_decl.c) */
void stmt_objects(Eval *ev, Stmt *s, Ast *call, const Cmd *c)
{
    (void)call;
    (void)c;
    if (s->nitems == 0)
        ev_declare_mech(ev, s->kw, NULL);
    for (int i = 0; i < s->nitems; i++)
        ev_declare_mech(ev, s->kw, s->items[i]);
}

static void keyword_stmt(Eval *ev, Stmt *s)
{
    const Cmd *c = cmd_keyword(s->kw);
    if (!c || !c->stfn)
        unreachable();          /* ODE, Save and Quit are statements of their own (exec) */
    if (!(c->flags & CMD_SIGNS))
        for (int i = 0; i < s->nitems; i++)
            if (s->items[i]->sign) {
                diag_error(s->items[i]->sign_loc, "a sign after a name is only allowed in a Constant declaration (Constant b+)");
                return;
            }
    c->stfn(ev, s, NULL, c);
}

/* ---- assignments ---- */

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
            mark_failed(ev, n->text, n->loc);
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

static void assign(Eval *ev, Stmt *s)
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
                    mark_failed(ev, n->text, n->loc);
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
                    mark_failed(ev, n->text, n->loc);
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
            if (!e)
                return;
            e->d[0]->def = v->s;
            e->def[0] = v->s;
            e->def_line[0] = s->line;
            e->def_text[0] = ast_source_raw(s->loc);
            respond(ev, e->name, v->s);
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
            mark_failed(ev, n->text, n->loc);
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
        e->d[0]->def = v;
        e->def[0] = v;
        e->def_line[0] = s->line;
        e->def_text[0] = ast_source_raw(s->loc);
        respond(ev, e->name, v);
        return;
    }
    switch (e->kind) {
    case E_NAME:
        if (marks) {
            diag_error(lhs->loc, "'%s' is an assigned quantity; its derivatives follow from its definition", e->name);
            return;
        }
        if (s->op == '=')
            diag_warning(n->loc, "'%s' is redefined; use ':=' to redefine on purpose", e->name);
        if (ex_depends_on(v, e->d[0])) {
            diag_error(s->rhs->loc, "'%s' is defined in terms of itself", e->name);
            return;
        }
        e->d[0]->def = v;
        e->def[0] = v;
        e->def_line[0] = s->line;
        e->def_text[0] = ast_source_raw(s->loc);
        ex_defs_changed();
        respond(ev, e->name, v);
        return;
    case E_CONST:
        if (marks) {
            diag_error(lhs->loc, "'%s' is a constant; it has no time derivative", e->name);
            return;
        }
        if (ex_depends_on(v, e->d[0])) {
            diag_error(s->rhs->loc, "'%s' is defined in terms of itself", e->name);
            return;
        }
        if ((e->has_value || e->cdef) && s->op == '=')
            diag_warning(n->loc, "'%s' is a constant with a value; the assignment replaces it", e->name);
        e->kind = E_NAME;
        e->d[0]->kind = SYM_NAME;
        e->d[0]->def = v;
        e->def[0] = v;
        e->def_line[0] = s->line;
        e->def_text[0] = ast_source_raw(s->loc);
        e->has_value = 0;
        e->cdef = NULL;
        ex_defs_changed();
        respond(ev, e->name, v);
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
        define_deriv(ev, e, marks, v, s, s->op, n->loc);
        return;
    case E_FRAME: case E_POINT: case E_ARRAY: case E_VEC: case E_DYAD:
        diag_error(n->loc, "'%s' is already declared (as '%s' at line %d)", n->text, e->name, e->loc.line);
        return;
    case E_FAILED:
        return;
    }
}

/* ---- Solve ---- */

typedef struct Unknown { Ent *e; int k; Sym *sym; Loc loc; } Unknown;

static int resolve_unknown(Eval *ev, Ast *a, Unknown *u)
{
    int marks = 0;
    Ast *n = a;
    if (n->kind == AST_MARK) {
        marks = n->marks;
        n = n->a;
    }
    if (n->kind != AST_NAME || n->suffix) {
        diag_error(a->loc, "Solve expects the names of the unknowns");
        return 0;
    }
    Ent *e = ev_lookup(ev, n->text);
    if (!e) {
        diag_error(n->loc, "'%s' is not declared", n->text);
        return 0;
    }
    if (e->kind == E_FAILED)
        return 0;
    if (e->kind == E_VAR && marks > e->order && marks <= MAX_ORDER) {
        /* a derivative above the declared order (language.md 1.4), reported once (Diagnostics) */
        if (marks > e->failed_order) {
            char q[MAX_ORDER + 1];
            memset(q, '\'', (size_t)marks);
            q[marks] = 0;
            diag_error(a->loc, "'%s%s' is not declared; declare Variable %s%s", e->name, q, e->name, q);
            e->failed_order = marks;
        }
        return 0;
    }
    if ((e->kind != E_VAR && e->kind != E_SPEC) || marks > e->order || marks > MAX_ORDER) {
        diag_error(a->loc, "'%s' cannot be solved for: it is not a variable, a derivative or a specified quantity",
                   ast_source_text(a->loc));
        return 0;
    }
    u->e = e;
    u->k = marks;
    u->sym = ev_deriv_sym(e, marks);
    u->loc = a->loc;
    return 1;
}

typedef struct ZeroSet { Unknown *u; int n; } ZeroSet;

static Ex *zero_unknowns(Sym *s, void *ctx)
{
    ZeroSet *z = ctx;
    for (int i = 0; i < z->n; i++)
        if (z->u[i].sym == s)
            return ex_zero;
    if (s->kind == SYM_NAME && s->def) {
        for (int i = 0; i < z->n; i++)
            if (ex_depends_on(s->def, z->u[i].sym))
                return ex_subst(s->def, zero_unknowns, ctx);
    }
    return NULL;
}

/* num/den, with a monomial denominator divided into each term of a sum:
 * (m*r*w^2 - G*M*m/r^2)/m gives r*w^2 - G*M/r^2 */
static Ex *over(Ex *num, Ex *den)
{
    if (num->kind != EX_ADD || den->kind == EX_ADD)
        return ex_div(num, den);
    int n = num->u.add.n;
    Ex **t = xmalloc((size_t)(n + 1) * sizeof *t);
    for (int i = 0; i < n; i++)
        t[i] = ex_div(ex_mul(ex_num(num->u.add.coefs[i]), num->u.add.terms[i]), den);
    t[n] = ex_div(ex_num(num->u.add.coef), den);
    Ex *r = ex_addv(n + 1, t);
    free(t);
    return r;
}

/* Does e mention one of the unknowns (through assigned names too)?  One pass over the
 * DAG with a visited set, instead of n derivatives per coefficient. */
static int mentions(Ex *e, const ZeroSet *z, IdSet *seen)
{
    if (e->kind == EX_NUM || !idset_add(seen, e->id))
        return 0;
    switch (e->kind) {
    case EX_NUM: return 0;
    case EX_SYM:
        for (int i = 0; i < z->n; i++)
            if (z->u[i].sym == e->u.sym)
                return 1;
        return e->u.sym->kind == SYM_NAME && e->u.sym->def && mentions(e->u.sym->def, z, seen);
    case EX_ADD:
        for (int i = 0; i < e->u.add.n; i++)
            if (mentions(e->u.add.terms[i], z, seen))
                return 1;
        return 0;
    case EX_MUL:
        for (int i = 0; i < e->u.mul.n; i++)
            if (mentions(e->u.mul.bases[i], z, seen))
                return 1;
        return 0;
    case EX_POW: return mentions(e->u.pow.base, z, seen) || mentions(e->u.pow.exp, z, seen);
    case EX_FN:
        for (int i = 0; i < e->u.fn.n; i++)
            if (mentions(e->u.fn.args[i], z, seen))
                return 1;
        return 0;
    }
    return 0;
}

/* eqs = A x - b with A and b free of the unknowns x; 0 (after the error) if not linear */
static int linear_system(Ex **eqs, Loc *locs, int n, Unknown *u, Ex **A, Ex **b)
{
    ZeroSet z = {u, n};
    Sym **xs = xmalloc((size_t)n * sizeof *xs);
    for (int k = 0; k < n; k++)
        xs[k] = u[k].sym;
    LinSplit *ls = ex_linear_split_begin(n, xs);      /* one memo for all the rows */
    for (int i = 0; i < n; i++) {
        /* one pass finds the coefficients of a visibly linear equation */
        if (ex_linear_split_next(ls, eqs[i], A + i * n, &b[i])) {
            b[i] = ex_neg(b[i]);
            continue;
        }
        for (int j = 0; j < n; j++) {
            Ex *a = ex_diff(eqs[i], u[j].sym);
            IdSet seen = {0};
            int dep = mentions(a, &z, &seen);
            idset_free(&seen);
            for (int k = 0; dep && k < n; k++) {
                Ex *dd = ex_diff(a, u[k].sym);
                if (!ex_is_zero(dd) && !expr_is_zero_numeric(dd, 3)) {
                    diag_error(locs[i], "equation %d is not linear in '%s'", i + 1, u[k].sym->name);
                    ex_linear_split_end(ls);
                    free(xs);
                    return 0;
                }
            }
            A[i * n + j] = dep ? ex_subst(a, zero_unknowns, &z) : a;
        }
        b[i] = ex_neg(ex_subst(eqs[i], zero_unknowns, &z));
    }
    ex_linear_split_end(ls);
    free(xs);
    return 1;
}

/* A pivot for the symbolic elimination: not identically zero.  It is evaluated at random
 * values of its symbols (in [0.5, 1.5]); a deep eliminated expression carries a large
 * rounding estimate, so a plain value well away from zero is the test here. */
static double pivot_value(Sym *s, void *ctx)
{
    uint64_t h = (uint64_t)s->id * 0x9e3779b97f4a7c15ull ^ (uint64_t)(intptr_t)ctx * 0xbf58476d1ce4e5b9ull;
    h ^= h >> 31;
    h *= 0x94d049bb133111ebull;
    h ^= h >> 29;
    return 0.5 + (double)(h >> 11) / 9007199254740992.0;
}

static int pivot_nonzero(Ex *e)
{
    for (intptr_t k = 1; k <= 3; k++) {
        double v = ex_eval(e, pivot_value, (void *)k);
        if (isfinite(v) && fabs(v) > 1e-9)
            return 1;
    }
    return !expr_is_zero_numeric(e, 2);
}

/* the determinant of an n x n matrix, n <= 3, by cofactors */
static Ex *det3(Ex **M, int n)
{
    if (n == 1)
        return M[0];
    if (n == 2)
        return ex_sub(ex_mul(M[0], M[3]), ex_mul(M[1], M[2]));
    Ex *t[6] = {
        ex_mul(M[0], ex_sub(ex_mul(M[4], M[8]), ex_mul(M[5], M[7]))),
        ex_neg(ex_mul(M[1], ex_sub(ex_mul(M[3], M[8]), ex_mul(M[5], M[6])))),
        ex_mul(M[2], ex_sub(ex_mul(M[3], M[7]), ex_mul(M[4], M[6]))),
    };
    return ex_addv(3, t);
}

/* eqs: lowered equations (= 0).  Solves symbolically; NULL on error. */
static Ex **solve_linear(Eval *ev, Ex **eqs, Loc *eqloc, int n, Unknown *u, Loc where)
{
    (void)ev;
    Ex **A = xmalloc((size_t)(n * n) * sizeof *A);
    Ex **b = xmalloc((size_t)n * sizeof *b);
    if (!linear_system(eqs, eqloc, n, u, A, b)) {
        free(A);
        free(b);
        return NULL;
    }
    if (n <= 3) {
        /* Cramer's rule with expanded determinants: small systems (kinematical equations,
         * planar mechanisms) come out in closed form, with sin^2+cos^2 collapsed */
        Ex *d = ex_expand(det3(A, n));
        if (!ex_is_zero(d) && !expr_is_zero_numeric(d, 2)) {
            Ex **x = arena_alloc((size_t)n * sizeof *x);
            for (int j = 0; j < n; j++) {
                Ex *M[9];
                for (int r = 0; r < n; r++)
                    for (int c = 0; c < n; c++)
                        M[r * n + c] = c == j ? b[r] : A[r * n + c];
                x[j] = over(ex_expand(det3(M, n)), d);
            }
            free(A);
            free(b);
            return x;
        }
    }
    /* Gaussian elimination on structurally non-zero pivots */
    int *perm = xmalloc((size_t)n * sizeof *perm);
    for (int i = 0; i < n; i++)
        perm[i] = i;
    for (int c = 0; c < n; c++) {
        int p = -1;
        for (int r = c; r < n; r++)
            if (!ex_is_zero(A[r * n + c]) && pivot_nonzero(A[r * n + c])) {
                p = r;
                break;
            }
        if (p < 0) {
            char names[512] = "";
            for (int j = 0; j < n; j++) {
                size_t l = strlen(names);
                snprintf(names + l, sizeof names - l, "%s'%s'", j ? ", " : "", u[j].sym->name);
            }
            diag_error(where, "cannot solve for %s: the coefficient matrix is singular", names);
            free(A);
            free(b);
            free(perm);
            return NULL;
        }
        if (p != c) {
            for (int j = 0; j < n; j++) {
                Ex *t = A[c * n + j];
                A[c * n + j] = A[p * n + j];
                A[p * n + j] = t;
            }
            Ex *t = b[c];
            b[c] = b[p];
            b[p] = t;
        }
        for (int r = c + 1; r < n; r++) {
            if (ex_is_zero(A[r * n + c]))
                continue;
            Ex *f = ex_div(A[r * n + c], A[c * n + c]);
            for (int j = c; j < n; j++)
                A[r * n + j] = ex_sub(A[r * n + j], ex_mul(f, A[c * n + j]));
            b[r] = ex_sub(b[r], ex_mul(f, b[c]));
        }
    }
    Ex **x = arena_alloc((size_t)n * sizeof *x);
    for (int i = n - 1; i >= 0; i--) {
        Ex *s = b[i];
        for (int j = i + 1; j < n; j++)
            s = ex_sub(s, ex_mul(A[i * n + j], x[j]));
        x[i] = over(s, A[i * n + i]);
    }
    free(A);
    free(b);
    free(perm);
    return x;
}

/* the equations of Solve's first argument, each meaning "= 0" */
static int equations(Eval *ev, Ast *eqa, PtrVec *eqs, PtrVec *locs)
{
    LowerCtx lc = {0};
    Val *l, *r = NULL;
    if (eqa->kind == AST_EQ) {
        l = ev_value(ev, eqa->a, &lc);
        r = ev_value(ev, eqa->b, &lc);
        if (!l || !r)
            return 0;
        if (l->kind == V_SCALAR && r->kind == V_SCALAR)
            dims_eq(eqa->name_loc, l, r);
    } else if (!(l = ev_value(ev, eqa, &lc)))
        return 0;
    int n = l->kind == V_SCALAR ? 1 : l->kind == V_ARRAY ? l->rows : l->kind == V_MATRIX ? l->rows * l->cols : -1;
    if (n < 0) {
        diag_error(eqa->loc, "Solve expects scalar equations, not %s", val_kind_name(l->kind));
        return 0;
    }
    for (int i = 0; i < n; i++) {
        Val *li = l->kind == V_SCALAR ? l : l->el[i];
        Ex *e;
        if (!li || li->kind != V_SCALAR) {
            diag_error(eqa->loc, "Solve expects scalar equations");
            return 0;
        }
        e = li->s;
        if (r) {
            Val *ri = r->kind == V_SCALAR ? r : (r->kind == V_ARRAY || r->kind == V_MATRIX) && i < r->rows * (r->cols ? r->cols : 1) ? r->el[i] : NULL;
            if (!ri || ri->kind != V_SCALAR) {
                diag_error(eqa->loc, "the two sides of the equations do not match");
                return 0;
            }
            e = ex_sub(e, ri->s);
        }
        vec_push(eqs, e);
        Loc *lp = arena_alloc(sizeof *lp);
        *lp = eqa->loc;
        vec_push(locs, lp);
    }
    return 1;
}

int ev_implicit_system(Eval *ev, Stmt *ode, Sym ***xo, Ex ***Ao, Ex ***bo)
{
    PtrVec eqs = {0}, locs = {0};
    if (!equations(ev, ode->args[0], &eqs, &locs))
        return -1;
    int n = ode->nargs - 1;
    if (n < 1) {
        diag_error(ode->kw_loc, "ODE(eqs, ...) needs the unknowns to solve for");
        return -1;
    }
    Unknown *u = arena_alloc((size_t)n * sizeof *u);
    for (int i = 0; i < n; i++) {
        if (!resolve_unknown(ev, ode->args[i + 1], &u[i]))
            return -1;
        Ent *e = u[i].e;
        if (e->def[u[i].k]) {
            diag_error(u[i].loc, "'%s' is already defined; ODE(eqs, ...) solves for undefined unknowns", u[i].sym->name);
            return -1;
        }
        if (e->kind == E_VAR && u[i].k != e->order) {
            diag_error(u[i].loc, "'%s' is not the highest derivative of '%s'", u[i].sym->name, e->name);
            return -1;
        }
    }
    if (eqs.n != n) {
        diag_error(ode->kw_loc, "%d equation%s but %d unknown%s", eqs.n, eqs.n == 1 ? "" : "s", n, n == 1 ? "" : "s");
        return -1;
    }
    Ex **A = arena_alloc((size_t)(n * n) * sizeof *A), **b = arena_alloc((size_t)n * sizeof *b);
    Sym **x = arena_alloc((size_t)n * sizeof *x);
    Ex **ev_eqs = arena_alloc((size_t)n * sizeof *ev_eqs);
    Loc *lv = arena_alloc((size_t)n * sizeof *lv);
    for (int i = 0; i < n; i++) {
        ev_eqs[i] = ev_apply_defs(ev, eqs.v[i]);
        lv[i] = *(Loc *)locs.v[i];
    }
    if (!linear_system(ev_eqs, lv, n, u, A, b))
        return -1;
    for (int i = 0; i < n; i++) {
        x[i] = u[i].sym;
        u[i].e->imp_order = u[i].k;
    }
    *xo = x;
    *Ao = A;
    *bo = b;
    return n;
}

/* ODE(Kane, unknowns) in the recursive form that GetDynamicsKane (or GetDynamicsLagrange) made (mech/aba.h),
 * when --eom asks for it or auto chooses it by size, the equations are still those it formed
 * and the unknowns are the rates of its speeds: n, the unknowns and the program; 0 when it
 * does not apply (the dense form is used), -1 on an error (reported) */
int ev_recursive_system(Eval *ev, Stmt *ode, Sym ***xo, MRec **ro)
{
    Ast *a0 = ode->nargs ? ode->args[0] : NULL;
    if (!a0 || a0->kind != AST_NAME || a0->suffix || ev->opt->eom == EOM_DENSE)
        return 0;
    Ent *e = ev_lookup(ev, a0->text);
    if (!e || e->kind != E_ARRAY || !e->rec || !e->val || e->val->kind != V_ARRAY)
        return 0;
    RecProg *rp = e->rec;
    int n = ode->nargs - 1;
    if (!e->rec_lazy) {
        if (ev->opt->eom == EOM_AUTO && rp->nu <= EOM_AUTO_MIN_SPEEDS)
            return 0;
        if (e->val->rows != rp->nu)
            return 0;
        for (int i = 0; i < rp->nu; i++)
            if (!e->val->el[i] || e->val->el[i]->kind != V_SCALAR || e->val->el[i]->s != e->rec_eqs[i])
                return 0;                   /* the script changed an equation */
    }
    if (n != rp->nu)
        return e->rec_lazy ? (diag_error(ode->kw_loc, "%d equation%s but %d unknown%s", rp->nu, rp->nu == 1 ? "" : "s", n,
                                         n == 1 ? "" : "s"), -1) : 0;
    Unknown *u = arena_alloc((size_t)n * sizeof *u);
    int *speed = arena_alloc((size_t)n * sizeof *speed);
    for (int i = 0; i < n; i++) {
        if (!resolve_unknown(ev, ode->args[i + 1], &u[i]))
            return -1;
        speed[i] = -1;
        for (int r = 0; r < rp->nu && speed[i] < 0; r++) {
            Ex *d = ex_dt(ex_sym(rp->u[r]));
            if (d->kind == EX_SYM && d->u.sym == u[i].sym)
                speed[i] = r;
        }
        if (speed[i] < 0 || u[i].e->def[u[i].k])
            return e->rec_lazy ? (diag_error(u[i].loc, "'%s' is not the rate of a generalized speed of '%s'",
                                             u[i].sym->name, e->name), -1) : 0;
    }
    MRec *m = arena_alloc(sizeof *m);
    m->n = rp->n;
    m->sym = arena_alloc((size_t)(rp->n + 1) * sizeof *m->sym);
    m->def = arena_alloc((size_t)(rp->n + 1) * sizeof *m->def);
    m->note = arena_alloc((size_t)(rp->n + 1) * sizeof *m->note);
    m->pivot = arena_alloc((size_t)rp->n + 1);
    m->seg = arena_alloc((size_t)(rp->n + 1) * sizeof *m->seg);
    m->segname = arena_alloc((size_t)(rp->n + 1) * sizeof *m->segname);
    for (int k = 0; k < rp->n; k++) {
        m->seg[k] = rp->s[k].seg;
        m->segname[k] = rp->s[k].segname;
        m->sym[k] = rp->s[k].sym;
        m->def[k] = ev_apply_defs(ev, rp->s[k].def);
        m->note[k] = rp->s[k].note;
        m->pivot[k] = (char)rp->s[k].pivot;
    }
    m->x = arena_alloc((size_t)n * sizeof *m->x);
    Sym **x = arena_alloc((size_t)n * sizeof *x);
    for (int i = 0; i < n; i++) {
        x[i] = u[i].sym;
        m->x[i] = ev_apply_defs(ev, rp->acc[speed[i]]);
        u[i].e->imp_order = u[i].k;
    }
    m->nbody = rp->nbody;
    m->njoint = rp->njoint;
    *xo = x;
    *ro = m;
    return n;
}

/* Solve eqs = 0 for the unknowns (ASTs of their names) and define them */
int ev_solve_exprs(Eval *ev, Stmt *s, Ex **eqs, Loc *locs, int n, Ast **unknowns, Loc where)
{
    Unknown *u = arena_alloc((size_t)n * sizeof *u);
    for (int i = 0; i < n; i++)
        if (!resolve_unknown(ev, unknowns[i], &u[i]))
            return 0;
    Ex **x = solve_linear(ev, eqs, locs, n, u, where);
    if (!x)
        return 0;
    for (int i = 0; i < n; i++)
        define_deriv(ev, u[i].e, u[i].k, x[i], s, '=', u[i].loc);
    return 1;
}

/* Solve (dt = 0) and SolveDt (dt = 1) */
static void solve_stmt(Eval *ev, Stmt *s, Ast *call, int dt)
{
    PtrVec eqs = {0}, locs = {0};
    int n = call->nargs - 1;
    Unknown *u = arena_alloc((size_t)n * sizeof *u);
    if (!equations(ev, call->args[0], &eqs, &locs)) {
        /* reported; the unknowns stay undefined without a second error at ODE() */
        for (int i = 0; i < n; i++)
            if (resolve_unknown(ev, call->args[i + 1], &u[i]))
                u[i].e->unsolved = 1;
        return;
    }
    for (int i = 0; i < n; i++)
        if (!resolve_unknown(ev, call->args[i + 1], &u[i]))
            return;
    if (eqs.n != n) {
        diag_error(call->name_loc, "%d equation%s but %d unknown%s", eqs.n, eqs.n == 1 ? "" : "s", n, n == 1 ? "" : "s");
        return;
    }
    Loc *lv = arena_alloc((size_t)n * sizeof *lv);
    for (int i = 0; i < n; i++) {
        lv[i] = *(Loc *)locs.v[i];
        eqs.v[i] = ev_apply_defs(ev, eqs.v[i]);
    }
    Ex **x = solve_linear(ev, (Ex **)eqs.v, lv, n, u, call->name_loc);
    if (!x) {
        for (int i = 0; i < n; i++)
            u[i].e->unsolved = 1;
        return;
    }
    if (ev->opt->check && !dt) {
        Sym **xs = arena_alloc((size_t)n * sizeof *xs);
        for (int i = 0; i < n; i++)
            xs[i] = u[i].sym;
        ev_check_solve(ev, call->args[0], (Ex **)eqs.v, xs, x, n);
    }
    for (int i = 0; i < n; i++) {
        Ent *e = u[i].e;
        define_deriv(ev, e, u[i].k, x[i], s, '=', u[i].loc);
        e->solved = 1;
    }
    if (!dt)
        return;
    /* SolveDt: the derivatives of each unknown up to its declared order */
    for (int i = 0; i < n; i++) {
        Ent *e = u[i].e;
        for (int k = u[i].k + 1; k <= e->order; k++) {
            e->def[k] = NULL;
            ex_defs_changed();
            Ex *d = ev_apply_defs(ev, ex_dt(ev_apply_defs(ev, e->def[k - 1])));
            define_deriv(ev, e, k, d, s, ':', u[i].loc);
        }
    }
}

/* {==== Animate( A, O {, X} ) (11.2) ==== */
static Ast *a_name(const char *text, int suffix, Loc loc)
{
    Ast *n = ast_new(AST_NAME, loc);
    n->text = text;
    n->suffix = suffix;
    return n;
}

static Ast *a_call(const char *f, Ast *x, Ast *y, Loc loc)
{
    Ast *c = ast_new(AST_CALL, loc);
    c->text = f;
    c->name_loc = loc;
    ast_add_arg(c, x);
    ast_add_arg(c, y);
    return c;
}

static void animate_col(Stmt *st, const char **names, const char **units, Ast *expr, const char *name, const char *unit)
{
    AstItem *it = arena_alloc(sizeof *it);
    it->loc = st->loc;
    it->target = expr;
    it->comma_before = 1;
    names[st->nitems] = name;
    units[st->nitems] = unit;
    AstItem **v = arena_alloc((size_t)(st->nitems + 1) * sizeof *v);
    if (st->nitems)
        memcpy(v, st->items, (size_t)st->nitems * sizeof *v);
    v[st->nitems++] = it;
    st->items = v;
}

/* One output list for X: t, the position of X's origin (X itself for a point) from O in A's
 * basis, and for a body or frame A_X[i,j] = Dot(Ai>, Xj>) row by row. */
static int animate_list(Eval *ev, Stmt *s, Ent *A, Ent *O, Ent *X, Loc loc)
{
    static const char *const xyz[3] = {"x", "y", "z"};
    Stmt *st = arena_alloc(sizeof *st);
    *st = *s;
    st->items = NULL;
    st->nitems = 0;
    OutList *o = arena_alloc(sizeof *o);
    o->stmt = st;
    o->animate = 1;
    o->names = arena_alloc(13 * sizeof *o->names);
    o->units = arena_alloc(13 * sizeof *o->units);
    animate_col(st, o->names, o->units, a_name("t", 0, loc), "t", "sec");
    const char *xo = X->kind == E_FRAME ? arena_printf("%so", X->name) : X->name;
    for (int i = 0; i < 3; i++) {
        Ast *pos = ast_new(AST_METHOD, loc);
        pos->text = "GetPosition";
        pos->name_loc = loc;
        pos->a = a_name(xo, 0, loc);
        ast_add_arg(pos, a_name(O->name, 0, loc));
        animate_col(st, o->names, o->units, a_call("Dot", pos, a_name(arena_printf("%s%s", A->name, xyz[i]), 1, loc), loc),
                    arena_printf("P_%s_%s[%d]", O->name, xo, i + 1), "m");
    }
    if (X->kind == E_FRAME)
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                animate_col(st, o->names, o->units,
                            a_call("Dot", a_name(arena_printf("%s%s", A->name, xyz[i]), 1, loc),
                                   a_name(arena_printf("%s%s", X->name, xyz[j]), 1, loc), loc),
                            arena_printf("%s_%s[%d,%d]", A->name, X->name, i + 1, j + 1), "noUnits");
    /* what the ODE statement will compute must be known here: one message, not one per column */
    for (int j = 1; j < st->nitems; j++) {
        LowerCtx lc = {0};
        if (!ev_value(ev, st->items[j]->target, &lc) || lc.failed)
            return 0;
    }
    vec_push(&ev->outlists, o);
    return 1;
}

void stmt_animate(Eval *ev, Stmt *s, Ast *a, const Cmd *c)
{
    (void)c;
    Ent *ent[256];
    int n = a->nargs;
    for (int i = 0; i < n; i++) {
        Ast *x = a->args[i];
        Ent *e = x->kind == AST_NAME && !x->suffix ? ev_lookup(ev, x->text) : NULL;
        if (e && e->kind == E_FAILED)
            return;
        int want_frame = i == 0, want_point = i == 1;
        if (!e || (want_frame && e->kind != E_FRAME) || (want_point && e->kind != E_POINT) ||
            (i >= 2 && e->kind != E_FRAME && e->kind != E_POINT)) {
            diag_error(x->loc, "Animate expects %s, not '%s'",
                       want_frame ? "a frame or body first" : want_point ? "a point second" : "bodies, frames, particles or points",
                       ast_source_text(x->loc));
            return;
        }
        ent[i] = e;
    }
    ev->animate = 1;
    if (n > 2) {
        for (int i = 2; i < n; i++)
            if (!animate_list(ev, s, ent[0], ent[1], ent[i], a->args[i]->loc))
                return;
        return;
    }
    /* every body, then every frame other than A, then every particle and declared point */
    for (int pass = 0; pass < 3; pass++)
        for (int i = 0; i < ev->ents.n; i++) {
            Ent *e = ev->ents.v[i];
            if ((pass == 0 && e->kind == E_FRAME && e->body) ||
                (pass == 1 && e->kind == E_FRAME && !e->body && e != ent[0]) ||
                (pass == 2 && e->kind == E_POINT && !e->created) ) {
                if (!animate_list(ev, s, ent[0], ent[1], e, a->loc))
                    return;
            }
        }
}
/* }==== */

/* SolveSetInput( eqs, x1 = guess1 [unit], ... ) (10.7): each guess is an Input item; the
 * equations are solved for the names when the program starts (ode.c builds the system). */
void stmt_setinput(Eval *ev, Stmt *s, Ast *a, const Cmd *c)
{
    (void)c;
    PtrVec eqs = {0}, locs = {0};
    if (!equations(ev, a->args[0], &eqs, &locs))
        return;
    int n = a->nargs - 1, bad = 0;
    SetInputStmt *si = arena_alloc(sizeof *si);
    si->stmt = s;
    si->n = n;
    si->eqs = (Ex **)eqs.v;
    si->x = arena_alloc((size_t)n * sizeof *si->x);
    for (int i = 0; i < n; i++) {
        Ast *g = a->args[i + 1];
        Ast *t = g->kind == AST_EQ ? g->a : g;
        Ast *nm = t->kind == AST_MARK ? t->a : t;
        if (g->kind != AST_EQ || g->op != '=' || nm->kind != AST_NAME || nm->suffix) {
            diag_error(g->loc, "SolveSetInput expects 'name = guess' after the equations");
            bad = 1;
            continue;
        }
        Ent *e = ev_lookup(ev, nm->text);
        if (e && e->kind == E_FAILED) {
            bad = 1;
            continue;
        }
        if (!e || !((e->kind == E_CONST && !e->cdef && t->kind != AST_MARK) || (e->kind == E_VAR && t->marks < e->order))) {
            diag_error(t->loc, "'%s' cannot be solved by SolveSetInput: it is not a state or a constant that takes an Input value",
                       ast_source_text(t->loc));
            bad = 1;
            continue;
        }
        for (int j = 0; j < i; j++)
            if (si->x[j] && name_eq(ast_source_text(si->x[j]->loc), ast_source_text(t->loc))) {
                diag_error(t->loc, "'%s' is listed twice", ast_source_text(t->loc));
                bad = 1;
            }
        si->x[i] = t;
        /* the guess: as `Input x = guess [unit]` */
        AstItem *it = arena_alloc(sizeof *it);
        it->loc = g->loc;
        it->target = t;
        it->value = g->b->kind == AST_UNIT ? g->b->a : g->b;
        it->unit = g->b->kind == AST_UNIT ? g->b->unit : NULL;
        it->eq_loc = g->name_loc;
        it->comma_before = 1;
        InputItem *in = arena_alloc(sizeof *in);
        in->item = it;
        in->stmt = s;
        vec_push(&ev->inputs, in);
    }
    if (eqs.n != n) {
        diag_error(a->name_loc, "SolveSetInput expects as many equations as unknowns: %d equation%s, %d unknown%s",
                   eqs.n, eqs.n == 1 ? "" : "s", n, n == 1 ? "" : "s");
        bad = 1;
    }
    if (!bad)
        vec_push(&ev->setinputs, si);
}

void stmt_solve(Eval *ev, Stmt *s, Ast *call, const Cmd *c)
{
    solve_stmt(ev, s, call, c->variant);
}

/* Constrain( Dependent[u2, u3] ): SolveDt( Dependent, u2, u3 ) */
void stmt_constrain(Eval *ev, Stmt *s, Ast *a, const Cmd *c)
{
    (void)c;
    if (a->args[0]->kind != AST_INDEX) {
        diag_error(a->name_loc, "Constrain expects Name[unknowns]");
        return;
    }
    Ast *ix = a->args[0];
    Ast *call = ast_new(AST_CALL, a->loc);
    call->text = "SolveDt";
    call->name_loc = a->name_loc;
    ast_add_arg(call, ix->a);
    for (int i = 0; i < ix->nargs; i++)
        ast_add_arg(call, ix->args[i]);
    solve_stmt(ev, s, call, 1);
}

/* Echo( expr {, expr} ): a scalar, vector, dyadic, matrix or array (11.2) */
void stmt_echo(Eval *ev, Stmt *s, Ast *a, const Cmd *c)
{
    (void)s;
    (void)c;
    for (int i = 0; i < a->nargs; i++) {
        LowerCtx lc = {0};
        Val *v = ev_value(ev, a->args[i], &lc);
        if (v && !lc.failed && (v->kind == V_FRAME || v->kind == V_POINT || v->kind == V_SET)) {
            diag_error(a->args[i]->loc, "Echo expects a scalar, a vector, a dyadic, a matrix or an array, got %s",
                       v->kind == V_SET ? "System" : val_kind_name(v->kind));
            continue;
        }
        if (v && !lc.failed)
            ev_respond_expr(ev, ast_source_text(a->args[i]->loc), v);
    }
}

/* Help, Plot, SetWorkingDirectory, Run (11.2), with or without parentheses */
void stmt_ignored(Eval *ev, Stmt *s, Ast *a, const Cmd *c)
{
    (void)ev;
    (void)s;
    diag_warning(a->kind == AST_CALL ? a->name_loc : a->loc, "'%s' is ignored by mgc", c->name);
}

/* a session setting of MotionGenesis (11.2): one warning per name */
void stmt_setting(Eval *ev, Stmt *s, Ast *a, const Cmd *c)
{
    (void)s;
    for (int i = 0; i < ev->settings.n; i++)
        if (ev->settings.v[i] == c)
            return;
    vec_push(&ev->settings, (void *)c);
    diag_warning(a->kind == AST_CALL ? a->name_loc : a->loc, "'%s' is ignored by mgc (a MotionGenesis session setting)", c->name);
}

/* Expand( name ), Factor( name, ... ) as a statement (CMD_REDEFINES): the result replaces the
 * name's definition (language.md 7.9); 1 if it did */
static int redefine_stmt(Eval *ev, Ast *a)
{
    if (a->nargs < 1 || a->args[0]->kind != AST_NAME || a->args[0]->suffix)
        return 0;
    Ent *e = ev_lookup(ev, a->args[0]->text);
    if (e && e->kind == E_ARRAY) {
        /* FactorQuadratic(Dynamics, u1, u2): each element, which replaces the array's */
        LowerCtx lc = {0};
        Val *v = ev_value(ev, a, &lc);
        if (v && v->kind == V_ARRAY && v->rows == e->val->rows) {
            for (int i = 0; i < v->rows; i++) {
                e->val->el[i] = v->el[i];
                ev_respond(ev, arena_printf("%s[%d]", e->name, i + 1), v->el[i]);
            }
        }
        return 1;
    }
    if (e && e->kind == E_NAME) {
        LowerCtx lc = {0};
        Ex *v = ev_lower(ev, a, &lc);
        if (v) {
            e->d[0]->def = v;
            e->def[0] = v;
            ex_defs_changed();
            respond(ev, e->name, v);
        }
        return 1;
    }
    return 0;
}

/* a lone expression: a command written as a statement (the STATEMENT rows of
 * base/command_list.h), a name mgc ignores, or a value to print */
static void expr_stmt(Eval *ev, Stmt *s)
{
    Ast *a = s->rhs;
    int bare = a->kind == AST_NAME && !a->suffix;
    if (bare || a->kind == AST_CALL) {
        const Cmd *ig = cmd_tagged(a->text, TAG_IGNORED);
        if (ig) {
            ig->stfn(ev, s, a, ig);
            return;
        }
        const Cmd *c = cmd_find(a->text, CK_STATEMENT);
        if (c && bare && c->lo > 0 && c->usage && !ev_lookup(ev, a->text)) {
            diag_error(a->loc, "%s expects %s", c->name, c->usage);      /* `Solve` alone */
            return;
        }
        if (c && !bare) {
            if (c->lo >= 0 && (a->nargs < c->lo || a->nargs > c->hi)) {
                diag_error(a->name_loc, "%s expects %s", c->name, c->usage);
                return;
            }
            c->stfn(ev, s, a, c);
            return;
        }
    }
    if (a->kind == AST_CALL) {
        const Cmd *c = cmd_find(a->text, CK_FUNCTION);
        if (c && (c->flags & CMD_REDEFINES) && redefine_stmt(ev, a))
            return;
    }
    LowerCtx lc = {0};
    Val *v = a->kind == AST_METHOD ? ev_method(ev, a, &lc, 1) : ev_value(ev, a, &lc);
    if (v && !lc.failed)
        ev_respond_expr(ev, ast_source_text(a->loc), v);
}

static void save_stmt(Eval *ev, Stmt *s)
{
    const char *stem = s->stem;
    size_t n = stem ? strlen(stem) : 0;
    int html = n > 5 && name_eq(stem + n - 5, ".html");
    int all = n > 4 && name_eq(stem + n - 4, ".all");
    if (!all && !html) {
        if (n > 4 && name_eq(stem + n - 4, ".txt"))
            diag_error(s->stem_loc, "'Save NAME.txt' is not supported by this version of mgc");
        else
            diag_error(stem ? s->stem_loc : s->kw_loc, "Save expects NAME.all or NAME.html");
        return;
    }
    tr_finish(ev);
    if (ev->opt->check)         /* mgc --check writes no files */
        return;
    FILE *f = fopen(stem, "w");
    if (!f) {
        diag_error(s->stem_loc, "cannot write '%s'", stem);
        return;
    }
    if (html) {
        fputs("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>", f);
        fputs(stem, f);
        fputs("</title></head><body>\n<pre>\n", f);
        for (size_t i = 0; i < ev->trn; i++) {
            char c = ev->tr[i];
            if (c == '&')
                fputs("&amp;", f);
            else if (c == '<')
                fputs("&lt;", f);
            else if (c == '>')
                fputs("&gt;", f);
            else
                fputc(c, f);
        }
        fputs("</pre>\n</body></html>\n", f);
    } else {
        fwrite(ev->tr, 1, ev->trn, f);
    }
    fclose(f);
}

static void exec(Eval *ev, Stmt *s)
{
    switch (s->kind) {
    case ST_KEYWORD: keyword_stmt(ev, s); return;
    case ST_ASSIGN: assign(ev, s); return;
    case ST_EXPR: expr_stmt(ev, s); return;
    case ST_ODE:
        ev->ode = s;
        return;
    case ST_SAVE: save_stmt(ev, s); return;
    case ST_QUIT: return;
    }
}

/* Every variable of declared order >= 1 has a defined derivative (implicit ODE). */
static int all_defined(Eval *ev)
{
    int any = 0;
    for (int i = 0; i < ev->ents.n; i++) {
        Ent *e = ev->ents.v[i];
        if (e->kind != E_VAR || e->order < 1)
            continue;
        int def = 0;
        for (int k = 0; k <= e->order; k++)
            def |= e->def[k] != NULL;
        if (!def)
            return 0;
        any = 1;
    }
    return any;
}

static const char *first_undefined(Eval *ev)
{
    for (int i = 0; i < ev->ents.n; i++) {
        Ent *e = ev->ents.v[i];
        if (e->kind != E_VAR || e->order < 1)
            continue;
        int def = 0;
        for (int k = 0; k <= e->order; k++)
            def |= e->def[k] != NULL;
        if (!def)
            return marks_name(e, e->order);
    }
    return NULL;
}

/* The program of several runs: named after the file (or -o NAME), each run's tables named by
 * its ODE statement; two runs may not write the same tables. */
static ModelRuns *program_runs(Eval *ev)
{
    ModelRuns *p = arena_alloc(sizeof *p);
    p->name = ev->opt->out_name ? ev->opt->out_name : ev->opt->base;
    p->source = ((Model *)ev->runs.v[0])->source;
    p->nrun = ev->runs.n;
    p->runs = (Model **)ev->runs.v;
    int bad = 0;
    for (int i = 0; i < p->nrun; i++) {
        p->c_only |= p->runs[i]->c_only;
        for (int j = 0; j < i; j++)
            if (strcmp(p->runs[i]->name, p->runs[j]->name) == 0 && !bad) {
                Stmt *s = ev->run_stmts.v[i];
                diag_error(s->stem ? s->stem_loc : s->kw_loc,
                           "the ODE statement at line %d already writes '%s'; give each run its own NAME",
                           ((Stmt *)ev->run_stmts.v[j])->line, p->runs[i]->name);
                bad = 1;
            }
    }
    if (!bad && ev_program_target(ev, p, (Stmt **)ev->run_stmts.v) < 0)
        bad = 1;
    return bad ? NULL : p;
}

/* language.md 0.12: a statement whose expansion (Explicit, definitions substituted,
 * derivatives) would exceed 10^8 nodes is `expression too large`; the environment variable
 * MGC_NODE_LIMIT=N (internal, for tests: building 10^8 nodes takes minutes and 10 GB) sets
 * another limit.  Each statement, and the model of each ODE statement, gets the limit anew
 * (sym's ex_node_budget); ev_value reports where it was spent, else the statement here. */
enum { NODE_LIMIT = 100000000 };

static void node_budget(Eval *ev)
{
    ex_node_budget(ev->node_limit);
    ev->too_large = 0;
    ex_clear_overflow();
}

/* 1 if the statement at loc went over the limit (reported once), or made a rational that
 * overflows 64 bits where ev_value did not see it (language.md 0.4: reported, never rounded
 * silently) */
static int over_limit(Eval *ev, Loc loc)
{
    if (ex_overflowed()) {
        ex_clear_overflow();
        diag_error(loc, "number too large for exact arithmetic");
        return 1;
    }
    if (!ex_budget_spent())
        return 0;
    if (!ev->too_large)
        diag_error(loc, "expression too large");
    ev->too_large = 1;
    return 1;
}

EvalResult eval_program(Program *prog, const EvalOptions *opt)
{
    Eval ev = {0};
    ev.opt = opt;
    ev.prog = prog;
    ev.node_limit = NODE_LIMIT;
    const char *lim = getenv("MGC_NODE_LIMIT");
    if (lim && *lim) {
        char *end;
        long n = strtol(lim, &end, 10);
        if (n > 0 && !*end)
            ev.node_limit = n;
    }
    ex_init();
    ex_set_deriv_hook(deriv_hook);
    dims_reset(opt->units);
    mech = NULL;
    ev.want_tr = opt->echo;
    for (int i = 0; i < prog->nstmts; i++)
        ev.want_tr |= prog->stmts[i]->kind == ST_SAVE;                /* a new model: mech_init on first use */
    int nfailed = 0;            /* the names of unknown statements, failed from their line on */
    int last_ode = -1, nodes = 0;
    for (int i = 0; i < prog->nstmts; i++)
        if (prog->stmts[i]->kind == ST_ODE) {
            last_ode = i;
            nodes++;
        }
    ev.multi = nodes > 1 || (last_ode >= 0 && prog->stmts[last_ode]->stem && strchr(prog->stmts[last_ode]->stem, '/'));
    for (int i = 0; i < prog->nstmts; i++) {
        Stmt *s = prog->stmts[i];
        diag_release(s->loc.end);   /* the parser's diagnostics up to the end of this statement */
        if (diag_too_many())
            break;
        for (; nfailed < prog->nfailed && prog->failed_locs[nfailed].line < s->line; nfailed++)
            mark_failed(&ev, prog->failed_names[nfailed], prog->failed_locs[nfailed]);
        tr_echo_through(&ev, s->line);
        ev.silent = s->silent;
        ev.cur = s;
        ev.pending_rec = NULL;
        ev.pending_eqs = NULL;
        ev.pending_lazy = 0;
        if (mech)
            mech->kin_gen++;            /* velocities formed from positions are kept for one statement */
        node_budget(&ev);
        if (s->kind == ST_ODE && i < last_ode) {
            /* an ODE statement before the last one: a run of the model as it stands (10.3) */
            Model *m = ev_build_model(&ev, s, NULL);
            if (over_limit(&ev, s->loc))
                m = NULL;
            if (m) {
                vec_push(&ev.runs, m);
                vec_push(&ev.run_stmts, s);
            }
            continue;
        }
        if (ev.ode && s->kind != ST_SAVE && s->kind != ST_QUIT) {
            diag_warning(s->loc, "statement after ODE has no effect on '%s'",
                         ev.ode->stem ? ev.ode->stem : opt->base);
            continue;
        }
        exec(&ev, s);
        over_limit(&ev, s->loc);
    }
    diag_release(INT_MAX);      /* the parser's diagnostics after the last statement */
    tr_echo_through(&ev, prog->quit_line ? prog->quit_line : 1 << 30);
    tr_finish(&ev);
    ev.silent = 0;

    EvalResult res = {NULL, NULL, 0};
    Stmt *ode = ev.ode;
    Stmt implicit = {0};
    if (!ode && !diag_too_many() && ev.saw_tfinal) {
        if (all_defined(&ev)) {
            implicit.kind = ST_ODE;
            implicit.loc = ev.tfinal_loc;
            ode = &implicit;
        } else {
            const char *u = first_undefined(&ev);
            diag_warning(ev.tfinal_loc, "no program is written: there is no ODE statement, and no equation defines '%s'",
                         u ? u : "?");
        }
    }
    if (ode && !diag_too_many()) {
        int multi = ev.runs.n > 0 || (ode->stem && strchr(ode->stem, '/'));
        node_budget(&ev);
        res.model = ev_build_model(&ev, ode, multi ? NULL : opt->out_name);
        if (over_limit(&ev, ode->loc))
            res.model = NULL;
        if (multi && res.model) {
            vec_push(&ev.runs, res.model);
            vec_push(&ev.run_stmts, ode);
            res.model = NULL;
            res.runs = program_runs(&ev);
        }
    }
    if (opt->check) {
        node_budget(&ev);
        ev_check_finish(&ev);
        over_limit(&ev, ode ? ode->loc : loc_none);
    }
    ex_node_budget(-1);         /* codegen has none */
    if (!res.model && !res.runs)
        ev_input_dims(&ev);
    for (int i = 0; res.runs && i < res.runs->nrun; i++)
        ev_model_dims(&ev, res.runs->runs[i]);
    dims_check(&ev);
    diag_flush_deferred();
    if (opt->echo)
        fwrite(ev.tr, 1, ev.trn, stdout);
    free(ev.tr);
    res.errors = diag_error_count();
    return res;
}
