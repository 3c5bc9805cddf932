/* eval/cmd_table.c - the handlers of the command table bound to its rows (base/command_list.h,
 * whose data base/commands.c holds), as Lua binds a library's functions with luaL_Reg; and the
 * dispatch: the row of a keyword statement, of a command written as a statement, of
 * `X.Name(...)` and of `Name(...)`, the receiver and count checks, the LATER and unknown names.
 * The layers below call a command through ev->calls (cmd_table_calls), which eval_program sets. */
#include "cmd_table.h"

#include "cmd_animate.h"
#include "cmd_decl.h"
#include "cmd_dyn.h"
#include "cmd_fn.h"
#include "cmd_force.h"
#include "cmd_get.h"
#include "cmd_kin.h"
#include "cmd_lin.h"
#include "cmd_mass.h"
#include "cmd_matrix.h"
#include "cmd_solve.h"
#include "cmd_stmt.h"

/* ---- the handlers, in the order of the rows ---- */

typedef struct CmdBind {
    CmdFn *fn;                  /* METHOD, FUNCTION */
    CmdScalarFn *sfn;           /* SCALAR, MATH_AS */
    CmdStmtFn *stfn;            /* KEYWORD, STATEMENT, SETTING */
} CmdBind;

#define cmd_none NULL
#define stmt_none NULL
static const CmdBind binds[] = {
#define KEYWORD(i, n, a, f, fl) {.stfn = stmt_##f},
#define STATEMENT(n, l, h, a, t, f, v, fl, u) {.stfn = stmt_##f},
#define METHOD(n, r, l, h, a, t, f, v, fl, u, wt, wy) {.fn = cmd_##f},
#define FUNCTION(n, l, h, a, t, f, v, fl, u) {.fn = cmd_##f},
#define SCALAR(n, l, h, a, t, f, v, fl) {.sfn = cmd_##f},
#define MATH(i, n, ar, a, cn, mn, pn) {.fn = NULL},
#define MATH_AS(n, ar, a, f, v) {.sfn = cmd_##f},
#define SETTING(n) {.stfn = stmt_setting},
#define PREDEFINED(i, n, fl) {.fn = NULL},
#include "command_list.h"
};
_Static_assert(sizeof binds / sizeof binds[0] == CMD_NROWS, "a handler for every row");

static const CmdBind *bind(const Cmd *c) { return &binds[c - cmd_rows]; }

/* ---- statements ---- */

/* Constant a, b; RigidBody B; ...: the KEYWORD row's handler */
void cmd_keyword_stmt(Eval *ev, Stmt *s)
{
    const Cmd *c = cmd_keyword(s->kw);
    if (!c || !bind(c)->stfn)
        unreachable();          /* ODE, Save and Quit are statements of their own (eval.c, exec) */
    if (!(c->flags & CMD_SIGNS))
        for (int i = 0; i < s->nitems; i++)
            if (s->items[i]->sign) {
                diag_error(s->items[i]->sign_loc, "a sign after a name is only allowed in a Constant declaration (Constant b+)");
                return;
            }
    bind(c)->stfn(ev, s, NULL, c);
}

/* a lone call or name that is a command written as a statement (a STATEMENT row), a name mgc
 * ignores (IGNORED, SETTING), or Expand( name ) (CMD_REDEFINES): run it, 1; else 0 */
int cmd_statement(Eval *ev, Stmt *s)
{
    Ast *a = s->rhs;
    int bare = a->kind == AST_NAME && !a->suffix;
    if (bare || a->kind == AST_CALL) {
        const Cmd *ig = cmd_tagged(a->text, TAG_IGNORED);
        if (ig) {
            bind(ig)->stfn(ev, s, a, ig);
            return 1;
        }
        const Cmd *c = cmd_find(a->text, CK_STATEMENT);
        if (c && bare && c->lo > 0 && c->usage && !ev_lookup(ev, a->text)) {
            diag_error(a->loc, "%s expects %s", c->name, c->usage);      /* `Solve` alone */
            return 1;
        }
        if (c && !bare) {
            if (c->lo >= 0 && (a->nargs < c->lo || a->nargs > c->hi)) {
                diag_error(a->name_loc, "%s expects %s", c->name, c->usage);
                return 1;
            }
            bind(c)->stfn(ev, s, a, c);
            return 1;
        }
    }
    if (a->kind == AST_CALL) {
        const Cmd *c = cmd_find(a->text, CK_FUNCTION);
        if (c && (c->flags & CMD_REDEFINES) && stmt_redefine(ev, a))
            return 1;
    }
    return 0;
}

/* ---- X.Name( args ) and Name( args ) ---- */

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
        for (const Cmd *t = cmd_rows; t->name; t++)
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
    if (r->kind == V_SET && (r->set->n < 0 || (r->set->massless && !(c && (c->recv & RV_FRAME))))) {
        /* System(Q1, Tip): a member that is not a particle or a body (a frame without mass is
         * one for the getters of frames, 7.1) */
        cmd_as_set(r->el[0], a->a->args[r->rows], c ? c->what : NULL, lc);
        return NULL;
    }
    if (!c || (!(c->flags & CMD_OWN_RECV) && !(c->recv & cmd_receiver_class(r))))
        return not_a_command(r, a, c, lc);
    if (c->lo >= 0 && !cmd_nargs(a, c->lo, c->hi, c->usage, lc))
        return NULL;
    return bind(c)->fn(ev, r, a, c, lc);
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
    return bind(c)->fn(ev, NULL, a, c, lc);
}

/* A call of a name that is no function: a LATER one, or an unknown one with the did-you-mean
 * hint among the math functions, the statements, the settings and the functions.  Reported
 * before anything about its arguments, which are not evaluated (language.md, "Diagnostics":
 * the name of a call comes first). */
static Ex *unknown_call(Ast *a, LowerCtx *lc)
{
    const Cmd *later = cmd_tagged(a->text, TAG_LATER);
    lc->failed = 1;
    if (later) {
        diag_error(a->name_loc, "'%s' is not supported by this version of mgc", later->name);
        return NULL;
    }
    int ntab = 0;
    for (const Cmd *t = cmd_rows; t->name; t++)
        ntab++;
    const char **cands = arena_alloc((size_t)(ntab + 1) * sizeof *cands);
    int nc = 0;
    static const CmdKind order[] = {CK_MATH, CK_STATEMENT, CK_SETTING, CK_FUNCTION};
    for (size_t k = 0; k < sizeof order / sizeof order[0]; k++)
        for (const Cmd *t = cmd_rows; t->name; t++)
            if ((t->kind == order[k] || (order[k] == CK_FUNCTION && t->kind == CK_SCALAR)) && t->tag != TAG_LATER)
                cands[nc++] = t->name;
    const char *hint = autolev_form(a->text, AL_CALL) ? " (an Autolev 4.1 statement)"     /* language.md 12 */
                       : diag_hint(a->text, (const char *const *)cands, nc);
    diag_error(a->name_loc, "'%s' is not a function%s", a->text, hint);
    return NULL;
}

/* first: the value of the first argument, already lowered (an element of an array that a
 * command applies to element by element, 0.8), or NULL */

/* Name( args ) of scalars: a SCALAR or MATH row, its arguments lowered to scalars first (first:
 * the value of the first argument, already lowered: an element of an array that a command
 * applies to element by element, 0.8, or NULL) */
static Ex *scalar_call(Eval *ev, Ast *a, Ex *first, LowerCtx *lc)
{
    const char *f = a->text;
    int n = a->nargs;
    /* as many as the call has (a fixed array of 64 made any call of 65 or more a SIGSEGV) */
    Ex **args = arena_alloc((size_t)(n ? n : 1) * sizeof *args);
    int nlow = n;
    const Cmd *c = cmd_find(f, CK_SCALAR), *m = cmd_find(f, CK_MATH);
    if (!c && !m)
        return unknown_call(a, lc);
    if (c && c->lo >= 0 && (n < c->lo || n > c->hi)) {
        cmd_arity_error(c->name, n < c->lo ? c->lo : c->hi, n, a->name_loc);
        lc->failed = 1;
        return NULL;
    }
    if (c && (c->flags & CMD_RAW_ARGS))
        return bind(c)->sfn(ev, a, first ? &first : NULL, n, c, lc);
    for (int i = 0; i < nlow; i++) {
        if (i == 0 && first) {
            args[0] = first;
            continue;
        }
        if (a->args[i]->kind == AST_EQ || a->args[i]->kind == AST_UNIT || a->args[i]->kind == AST_SPAN) {
            diag_error(a->args[i]->loc, "unexpected '%s' in the arguments of %s",
                       a->args[i]->kind == AST_EQ ? "=" : a->args[i]->kind == AST_SPAN ? "range" : "unit", f);
            lc->failed = 1;
            return NULL;
        }
        Val *v = ev_value(ev, a->args[i], lc);
        args[i] = NULL;
        if (v && v->kind != V_SCALAR) {
            diag_error(a->args[i]->loc, "%s expects a scalar, got %s", f, val_kind_name(v->kind));
            lc->failed = 1;
        } else if (v)
            args[i] = v->s;
    }
    if (lc->failed)
        return NULL;
    for (int i = 0; i < nlow; i++)
        if (!args[i])
            return NULL;
    if (m && bind(m)->sfn)
        return bind(m)->sfn(ev, a, args, n, m, lc);          /* sinDegrees, ...: written with another */
    if (m) {
        FnId fn = (FnId)m->variant;
        int want = fn_arity(fn);
        if (want == -1 && n < 2) {
            diag_error(a->name_loc, "%s expects 2 or more arguments, got %d", fn_name(fn), n);
            lc->failed = 1;
            return NULL;
        }
        if (want >= 0 && n != want) {
            cmd_arity_error(fn_name(fn), want, n, a->name_loc);
            lc->failed = 1;
            return NULL;
        }
        switch (fn) {
        case FN_SIN: case FN_COS: case FN_TAN: case FN_ASIN: case FN_ACOS: case FN_ATAN: case FN_SINH: case FN_COSH:
        case FN_TANH: case FN_EXP: case FN_LOG: case FN_LOG10:
            dims_kind(a->args[0]->loc, val_scalar(args[0]), udim_none(), arena_printf("the argument of %s", fn_name(fn)));
            break;
        case FN_ATAN2: case FN_MIN: case FN_MAX:
            for (int i = 1; i < n; i++)
                dims_same(a->args[i]->loc, fn_name(fn), val_scalar(args[0]), ast_source_text(a->args[0]->loc),
                          val_scalar(args[i]), ast_source_text(a->args[i]->loc));
            break;
        case FN_ABS: case FN_SIGN: case FN_FLOOR: case FN_CEIL: case FN_ROUND: case FN_INT: case FN_COUNT:
            break;
        }
        int sg;
        if (fn == FN_ABS && (sg = ev_const_sign(args[0])) != 0)
            return sg > 0 ? args[0] : ex_neg(args[0]);      /* Constant b+: abs(b) is b (1.3) */
        if ((fn == FN_LOG || fn == FN_LOG10) && args[0]->kind == EX_NUM && num_sign(args[0]->u.num) < 0) {
            diag_error(a->loc, "log of a negative number");
            lc->failed = 1;
            return NULL;
        }
        return ex_fn(fn, n, args);
    }
    return bind(c)->sfn(ev, a, args, n, c, lc);
}

/* Name( args ) as a value: a FUNCTION row, else the scalar forms */
static Val *call_value(Eval *ev, Ast *a, LowerCtx *lc)
{
    int handled = 0;
    Val *v = ev_mech_call(ev, a, lc, 0, &handled);
    if (handled)
        return v;
    Ex *e = scalar_call(ev, a, NULL, lc);
    return e ? val_scalar(e) : NULL;
}

static Val *method_value(Eval *ev, Ast *a, LowerCtx *lc) { return ev_method(ev, a, lc, 0); }

const EvCalls cmd_table_calls = {call_value, method_value, scalar_call};
