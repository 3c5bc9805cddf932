/* eval/eval.c - runs the statements of a script in order (MotionGenesis is sequential): each
 * statement to its handler (cmd_table.c, assign.c), the ODE statements to their models
 * (ode.c), the runs, the node budget, Save; the top of eval/ (docs/design.md, "eval/ in
 * layers"). */
#include "eval.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "assign.h"
#include "check.h"
#include "cmd_table.h"
#include "ent.h"
#include "ode.h"

/* a lone expression: a command written as a statement, a name mgc ignores (cmd_table.c), or a
 * value to print */
static void expr_stmt(Eval *ev, Stmt *s)
{
    if (cmd_statement(ev, s))
        return;
    Ast *a = s->rhs;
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

/* The variables named in a failed statement (a command, or an assignment to a derivative):
 * it may have been the one that defined their derivatives (`B.SetRotationMatrixODE( A, ...,
 * e0, e1, e2, e3 )`), so the ODE statement does not report them undefined (language.md,
 * "Diagnostics": one mistake, one message) */
static void failed_names(Eval *ev, const Ast *a)
{
    if (!a)
        return;
    if (a->kind == AST_NAME && !a->suffix) {
        Ent *e = ev_lookup_in(ev, a->text, 0);
        if (e && e->kind == E_VAR)
            e->undef_quiet = 1;
        return;
    }
    failed_names(ev, a->a);
    failed_names(ev, a->b);
    for (int i = 0; i < a->nargs; i++)
        failed_names(ev, a->args[i]);
}

static void statement_failed(Eval *ev, Stmt *s)
{
    if (s->kind == ST_EXPR)
        failed_names(ev, s->rhs);
    else if (s->kind == ST_ASSIGN && s->lhs && s->lhs->kind == AST_MARK)
        failed_names(ev, s->lhs);
}

static void exec(Eval *ev, Stmt *s)
{
    switch (s->kind) {
    case ST_KEYWORD: cmd_keyword_stmt(ev, s); return;
    case ST_ASSIGN: ev_assign(ev, s); return;
    case ST_EXPR: expr_stmt(ev, s); return;
    case ST_ODE:
        ev->ode = s;
        return;
    case ST_SAVE: save_stmt(ev, s); return;
    case ST_QUIT: return;
    }
}

/* The first variable of declared order >= 1 none of whose derivatives is defined, or NULL;
 * *any says whether there is such a variable at all (an implicit ODE needs one, and none undefined). */
static Ent *first_undefined(Eval *ev, int *any)
{
    *any = 0;
    for (int i = 0; i < ev->ents.n; i++) {
        Ent *e = ev->ents.v[i];
        if (e->kind != E_VAR || e->order < 1)
            continue;
        int def = 0;
        for (int k = 0; k <= e->order; k++)
            def |= e->def[k] != NULL;
        if (!def)
            return e;
        *any = 1;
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
    /* the target first: `ODE() bmi`, `Input x := 2`, `ODE() bmi.m` is a second target (10.3) */
    int bad = ev_program_target(ev, p, (Stmt **)ev->run_stmts.v) < 0;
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

/* The transcript's z's (11.1, large responses) are not called as a name of the script is; the
 * environment variable MGC_LINE_LIMIT=N (internal, for tests) gives lines of N characters
 * instead of 20,000. */
static int name_taken(const char *name, void *ctx) { return ev_lookup(ctx, name) != NULL; }

static Zp *transcript_names(Eval *ev)
{
    Zp *z = zp_new();
    zp_set_taken(z, name_taken, ev);
    const char *lim = getenv("MGC_LINE_LIMIT");
    char *end;
    long n = lim && *lim ? strtol(lim, &end, 10) : 0;
    if (n >= 100 && n <= 1000000000 && !*end)
        zp_set_limits(z, (int)n, n / 4 < 200 ? (int)(n / 4) : 200);
    return z;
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

/* Does the script give units (language.md 9.6)?  A unit of mass or length anywhere, or a
 * SetUnitSystem; the units of angle and of time alone (deg, rad, s, min, ...) do not count. */
static int script_units(const Program *prog)
{
    for (int i = 0; i < prog->nunits; i++) {
        UnitValue u;
        if (!unit_lookup(prog->units[i]->name, &u) ||
            (!udim_is_none(u.dim) && !udim_eq(u.dim, udim_base(UD_T))))
            return 1;
    }
    for (int i = 0; i < prog->nstmts; i++) {
        const Stmt *s = prog->stmts[i];
        Keyword k = s->kind == ST_KEYWORD ? s->kw
                    : s->kind == ST_EXPR && s->rhs && s->rhs->kind == AST_CALL ? kw_lookup(s->rhs->text) : KW_NONE;
        if (k == KW_SETUNITSYSTEM || k == KW_UNITSYSTEM)
            return 1;
    }
    return 0;
}

/* what the memory budget's message names while an ODE statement's model is formed */
static const char *model_what(Eval *ev, Stmt *s)
{
    return arena_printf("the model of '%s'", s->stem ? s->stem : ev->opt->base);
}

static Eval *running;            /* eval_program's, for eval_flush_transcript */

void eval_flush_transcript(void)
{
    if (running && running->opt->echo && running->tr)
        fwrite(running->tr, 1, running->trn, stdout);
    running = NULL;
}

EvalResult eval_program(Program *prog, const EvalOptions *opt)
{
    Eval ev = {0};
    running = &ev;
    ev.opt = opt;
    ev.calls = &cmd_table_calls;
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
    ex_set_deriv_hook(ev_deriv_hook);
    ex_set_digits(7);           /* language.md 11.1, until a SetDigits */
    dims_reset(opt->units, !opt->units_given && !script_units(prog));
    ev.zp = transcript_names(&ev);
    mech = NULL;
    ev.want_tr = opt->echo;
    for (int i = 0; i < prog->nstmts; i++)
        ev.want_tr |= prog->stmts[i]->kind == ST_SAVE;                /* a new model: mech_init on first use */
    int nfailed = 0;            /* the names of unknown statements, failed from their line on */
    int last_ode = -1, nodes = 0;
    /* twin[i]: `ODE() bmi.m` right after `ODE() bmi`, the same run in another target (10.3) */
    char *twin = arena_alloc((size_t)prog->nstmts + 1);
    for (int i = 0; i < prog->nstmts; i++) {
        twin[i] = i > 0 && ev_ode_twin(&ev, prog->stmts[i - 1], prog->stmts[i]);
        if (prog->stmts[i]->kind == ST_ODE && !twin[i]) {
            last_ode = i;
            nodes++;
        }
    }
    ev.multi = nodes > 1 || (last_ode >= 0 && prog->stmts[last_ode]->stem && strchr(prog->stmts[last_ode]->stem, '/'));
    for (int i = 0; i < prog->nstmts; i++) {
        Stmt *s = prog->stmts[i];
        diag_release(s->loc.end);   /* the parser's diagnostics up to the end of this statement */
        if (diag_too_many())
            break;
        for (; nfailed < prog->nfailed && prog->failed_locs[nfailed].line < s->line; nfailed++)
            ev_mark_failed(&ev, prog->failed_names[nfailed], prog->failed_locs[nfailed]);
        tr_echo_through(&ev, s->line);
        ev.silent = s->silent;
        ev.cur = s;
        ev.ct_srcs.n = 0;           /* the values at compile time this statement uses (7.7) */
        diag_set_current(s->loc, NULL);     /* where the memory budget is reported (base.h) */
        ev.pending_rec = NULL;
        ev.pending_eqs = NULL;
        ev.pending_lazy = 0;
        if (mech)
            mech->kin_gen++;            /* velocities formed from positions are kept for one statement */
        node_budget(&ev);
        ent_refresh_standins(&ev, ev_apply_defs);
        if (twin[i]) {
            /* its own program of one run, named by its NAME */
            int multi = ev.multi;
            ev.multi = 0;
            diag_set_what(model_what(&ev, s));
            Model *m = ev_build_model(&ev, s, NULL);
            ev.multi = multi;
            if (over_limit(&ev, s->loc))
                m = NULL;
            if (m)
                vec_push(&ev.twins, m);
            continue;
        }
        if (s->kind == ST_ODE && i < last_ode) {
            /* an ODE statement before the last one: a run of the model as it stands (10.3) */
            diag_set_what(model_what(&ev, s));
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
        int errors = diag_error_count();
        exec(&ev, s);
        over_limit(&ev, s->loc);
        if (diag_error_count() > errors)
            statement_failed(&ev, s);
    }
    diag_release(INT_MAX);      /* the parser's diagnostics after the last statement */
    tr_echo_through(&ev, prog->quit_line ? prog->quit_line : 1 << 30);
    tr_finish(&ev);
    ev.silent = 0;

    EvalResult res = {NULL, NULL, (Model **)ev.twins.v, ev.twins.n, 0};
    Stmt *ode = ev.ode;
    Stmt implicit = {0};
    if (!ode && !diag_too_many() && ev.saw_tfinal) {
        int any;
        Ent *u = first_undefined(&ev, &any);
        if (any && !u) {
            implicit.kind = ST_ODE;
            implicit.loc = ev.tfinal_loc;
            ode = &implicit;
        } else {
            diag_warning(ev.tfinal_loc, "no program is written: there is no ODE statement, and no equation defines '%s'",
                         u ? ev_marks_name(u, u->order) : "?");
        }
    }
    if (ode && !diag_too_many()) {
        int multi = ev.runs.n > 0 || (ode->stem && strchr(ode->stem, '/'));
        node_budget(&ev);
        diag_set_current(ode->loc, model_what(&ev, ode));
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
        diag_set_current(ode ? ode->loc : loc_none, "the check of the equations of motion (--check)");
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
    running = NULL;
    if (opt->echo)
        fwrite(ev.tr, 1, ev.trn, stdout);
    free(ev.tr);
    tr_free(&ev);
    res.errors = diag_error_count();
    return res;
}

void ev_list_commands(FILE *out) { cmd_print_table(out); }
