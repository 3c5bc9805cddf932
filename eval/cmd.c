/* eval/cmd.c - the table of commands and their dispatch: ev_method, ev_mech_call,
 * ev_lower_call; the helpers shared by the command families (cmd.h). */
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

/* ---- the table: the rows of base/command_list.h, each with its handler bound ---- */

#define cmd_none NULL
#define stmt_none NULL
const Cmd cmd_table[] = {
#define KEYWORD(i, n, a, f, fl) {.name = n, .kind = CK_KEYWORD, .lo = -1, .args = a, .stfn = stmt_##f, .variant = KW_##i, .flags = fl},
#define STATEMENT(n, l, h, a, t, f, v, fl, u) \
    {.name = n, .kind = CK_STATEMENT, .tag = TAG_##t, .lo = l, .hi = h, .args = a, .usage = u, .stfn = stmt_##f, .variant = v, .flags = fl},
#define METHOD(n, r, l, h, a, t, f, v, fl, u, wt, wy) \
    {.name = n, .kind = CK_METHOD, .tag = TAG_##t, .recv = r, .lo = l, .hi = h, .args = a, .usage = u, .fn = cmd_##f, .variant = v, \
     .flags = fl, .what = wt, .why = wy},
#define FUNCTION(n, l, h, a, t, f, v, fl, u) \
    {.name = n, .kind = CK_FUNCTION, .tag = TAG_##t, .lo = l, .hi = h, .args = a, .usage = u, .fn = cmd_##f, .variant = v, .flags = fl},
#define SCALAR(n, l, h, a, t, f, v, fl) \
    {.name = n, .kind = CK_SCALAR, .tag = TAG_##t, .lo = l, .hi = h, .args = a, .sfn = cmd_##f, .variant = v, .flags = fl},
#define MATH(i, n, ar, a, cn, mn, pn) \
    {.name = n, .kind = CK_MATH, .lo = (ar) < 0 ? 2 : (ar), .hi = (ar) < 0 ? CMD_MANY : (ar), .args = a, .variant = FN_##i},
#define MATH_AS(n, ar, a, f, v) {.name = n, .kind = CK_MATH, .lo = ar, .hi = ar, .args = a, .sfn = cmd_##f, .variant = v},
#define SETTING(n) {.name = n, .kind = CK_SETTING, .tag = TAG_IGNORED, .lo = 0, .hi = CMD_MANY, .args = "any...", .stfn = stmt_setting, \
                   .flags = CMD_WORDS},
#define PREDEFINED(i, n, fl) {.name = n, .kind = CK_NAME, .lo = -1, .variant = PRE_##i, .flags = fl},
#include "command_list.h"
    {.name = NULL}};

const Cmd *cmd_find(const char *name, CmdKind kind)
{
    for (const Cmd *c = cmd_table; c->name; c++)
        if (c->kind == kind && c->tag == TAG_CORE && name_eq(c->name, name))
            return c;
    return NULL;
}

const Cmd *cmd_named(const char *name)
{
    for (const Cmd *c = cmd_table; c->name; c++)
        if (name_eq(c->name, name))
            return c;
    return NULL;
}

const Cmd *cmd_keyword(Keyword kw)
{
    for (const Cmd *c = cmd_table; c->name; c++)
        if (c->kind == CK_KEYWORD && c->variant == (int)kw)
            return c;
    return NULL;
}

const Cmd *cmd_tagged(const char *name, CmdTag tag)
{
    for (const Cmd *c = cmd_table; c->name; c++)
        if (c->tag == tag && name_eq(c->name, name))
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
#define R(bit, word, text) {bit, text},
        CMD_RECEIVERS(R)
#undef R
    };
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
    else if (c) {
        /* a known command on the wrong kind of object (or on a value that is none): which objects
         * take it, and for a point command on a frame or body, its points (B.GetVelocity(N) means
         * Bcm's or Bo's) */
        const char *pts = "";
        if (r->kind == V_FRAME && (c->recv & RV_POINTS) && !(c->recv & RV_FRAMES))
            pts = r->f->body ? arena_printf(" (%scm.%s or %so.%s)", r->f->name, c->name, r->f->name, c->name)
                             : arena_printf(" (%so.%s)", r->f->name, c->name);
        diag_error(a->name_loc, "'%s' is %s; '%s' is a command of %s%s", cmd_val_name(r, a->a), cmd_object_desc(r),
                   c->name, cmd_receivers_text(c->recv), pts);
    }
    else {
        /* language.md, "Diagnostics": an unknown command, with the nearest command of this receiver */
        unsigned cls = cmd_receiver_class(r);
        PtrVec names = {0};
        for (const Cmd *t = cmd_table; t->name; t++)
            if (t->kind == CK_METHOD && t->tag == TAG_CORE && (t->recv & cls))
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
    const Cmd *c = cmd_find(a->text, CK_METHOD);
    const Cmd *later = c ? NULL : cmd_tagged(a->text, TAG_LATER);
    if (later) {                /* the name comes first (language.md, "Diagnostics") */
        diag_error(a->name_loc, "'%s' is not supported by this version of mgc", later->name);
        lc->failed = 1;
        return NULL;
    }
    cmd_ensure_mech(ev);
    if (c && !(c->flags & CMD_NO_N) && !cmd_need_N(a->loc, lc))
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
    const Cmd *c = cmd_find(a->text, CK_FUNCTION);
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

/* ---- mgc --commands ---- */

static const char *const kind_words[] = {
    [CK_KEYWORD] = "keyword", [CK_STATEMENT] = "statement", [CK_METHOD] = "method", [CK_FUNCTION] = "function",
    [CK_SCALAR] = "function", [CK_MATH] = "math", [CK_SETTING] = "setting", [CK_NAME] = "name"};
static const char *const tag_words[] = {[TAG_CORE] = "CORE", [TAG_LATER] = "LATER", [TAG_IGNORED] = "ignored"};

/* the receivers as words: "frame,body" */
static const char *receiver_words(unsigned recv)
{
    static const struct { unsigned bit; const char *word; } words[] = {
#define R(bit, word, text) {bit, word},
        CMD_RECEIVERS(R)
#undef R
    };
    const char *out = "";
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        if (recv & words[i].bit)
            out = arena_printf("%s%s%s", out, *out ? "," : "", words[i].word);
    return *out ? out : "-";
}

/* mgc --commands: one line per name and kind, in the order of the table, seven fields
 * separated by tabs (docs/commands.md):
 *   NAME  KIND  TAG  RECEIVERS  COUNT  ARGS  USAGE
 * KIND keyword, statement, method, function, math, setting or name (a FUNCTION and the SCALAR of
 * its name are one function, with the lowest count of the two); TAG CORE, LATER or ignored;
 * RECEIVERS the receivers of a method (frame, body, point, particle, system) or "-"; COUNT
 * "lo..hi", "lo..n" (any number from lo), "any", or "-" for a name; ARGS the kinds of the arguments, "-" for
 * none; USAGE what `NAME expects`, or "-".  Read by tests/e2e/commands.sh, name_lists.sh and
 * the script generator. */
void ev_list_commands(FILE *out)
{
    for (const Cmd *c = cmd_table; c->name; c++) {
        const char *kind = kind_words[c->kind];
        int dup = 0, lo = c->lo, hi = c->hi;
        for (const Cmd *d = cmd_table; d < c && !dup; d++)
            dup = name_eq(d->name, c->name) && kind_words[d->kind] == kind;
        if (dup)
            continue;
        for (const Cmd *d = c + 1; d->name; d++)
            if (name_eq(d->name, c->name) && kind_words[d->kind] == kind && d->lo >= 0 && (lo < 0 || d->lo < lo))
                lo = d->lo;
        fprintf(out, "%s\t%s\t%s\t%s\t", c->name, kind, tag_words[c->tag], c->kind == CK_METHOD ? receiver_words(c->recv) : "-");
        if (c->kind == CK_NAME)
            fprintf(out, "-");
        else if (lo < 0)
            fprintf(out, "any");
        else if (hi == CMD_MANY)
            fprintf(out, "%d..n", lo);
        else
            fprintf(out, "%d..%d", lo, hi);
        fprintf(out, "\t%s\t%s\n", c->args && *c->args ? c->args : "-", c->usage ? c->usage : "-");
    }
}
