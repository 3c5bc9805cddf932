/* eval/cmd_stmt.c - the statement keywords of quantities (language.md 1, 9.4, 10.1, 10.2):
 * Constant, Variable, Specified, Input, Output, OutputPlot, SetUnitSystem, and the objects'
 * keywords (cmd_decl.c); Echo, the names mgc ignores (11.2), and Expand( name ) as a statement. */
#include "cmd_stmt.h"

#include <math.h>
#include <string.h>
#include <strings.h>

#include "cmd_decl.h"
#include "ent.h"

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
                ev_mark_failed(ev, names[i], t.name->loc);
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
            ev_mark_failed(ev, t.name->text, t.name->loc);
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
        cmd_respond_ex(ev, e->name, v);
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
            ent_define(ev, e, kind == E_SPEC ? 0 : t.marks, v, s, '=', it->value->loc);
    }
}

static void output_list(Eval *ev, Stmt *s, int plot, const char *kw)
{
    if (s->nitems == 0) {
        /* an empty list would be a table of no columns (language.md 10.2: one column at least) */
        diag_error(s->loc, "%s needs at least one column", kw);
        return;
    }
    int bad = 0;
    for (int i = 0; i < s->nitems; i++) {
        AstItem *it = s->items[i];
        if (it->value) {
            const char *name = it->target->kind == AST_NAME ? it->target->text : ast_source_text(it->target->loc);
            diag_error(it->eq_loc, "'=' is not allowed in an Output list; define '%s' in its own statement first", name);
            if (it->target->kind == AST_NAME)
                ev_mark_failed(ev, it->target->text, it->target->loc);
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
        static const char *const tpar[] = {"tInitial", "tFinal", "tStep", "integStp", "integStep"};
        UnitValue u;
        for (int k = 0; k < 5; k++)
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
    output_list(ev, s, 0, c->name);
}

void stmt_output_plots(Eval *ev, Stmt *s, Ast *call, const Cmd *c)
{
    (void)call;
    output_list(ev, s, 1, c->name);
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

/* SetDigits( n ): the numbers of later responses with n significant digits (11.2) */
void stmt_set_digits(Eval *ev, Stmt *s, Ast *a, const Cmd *c)
{
    (void)s;
    LowerCtx lc = {0};
    Ex *v = ev_lower(ev, a->args[0], &lc);
    double n;
    if (!v)
        return;
    if (!ev_numeric(ev, v, &n, NULL) || n != floor(n) || n < 1 || n > 17) {
        diag_error(a->args[0]->loc, "%s expects %s", c->name, c->usage);
        return;
    }
    ex_set_digits((int)n);
}

/* `Code NAME( ... )` other than `Code ODE()`, which the parser makes an ODE statement (11.2):
 * `Code Algebraic( ... )` and `Code Nonlinear( ... )` are LATER rows, anything else unknown */
void stmt_code(Eval *ev, Stmt *s, Ast *call, const Cmd *c)
{
    (void)ev;
    (void)call;
    (void)c;
    const char *name = arena_printf("Code %s", s->rhs->text);
    const Cmd *later = cmd_tagged(name, TAG_LATER);
    if (later) {
        diag_error(s->kw_loc, "'%s' is not supported by this version of mgc", later->name);
        return;
    }
    /* the hint among Code ODE and the table's other `Code X` rows */
    const char *forms[8];
    int nf = 0;
    forms[nf++] = arena_printf("%s %s", kw_name(KW_CODE), kw_name(KW_ODE));
    size_t len = strlen(kw_name(KW_CODE));
    for (const Cmd *t = cmd_rows; t->name && nf < 8; t++)
        if (t->kind == CK_STATEMENT && strncasecmp(t->name, kw_name(KW_CODE), len) == 0 && t->name[len] == ' ')
            forms[nf++] = t->name;
    diag_error(s->kw_loc, "unknown statement '%s'%s", name, diag_hint(name, forms, nf));
}

/* Expand( name ), Factor( name, ... ) as a statement (CMD_REDEFINES): the result replaces the
 * name's definition (language.md 7.9); 1 if it did */
int stmt_redefine(Eval *ev, Ast *a)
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
        if (v)
            ent_define(ev, e, 0, v, NULL, 0, a->loc);     /* the definition's line and text stay */
        return 1;
    }
    return 0;
}
