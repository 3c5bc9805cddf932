/* eval/cmd_solve.c - the solving statements (language.md 7.4, 6, 10.7): Solve, SolveDt,
 * Constrain and SolveSetInput. */
#include "cmd_solve.h"

#include <string.h>

#include "check.h"
#include "ent.h"

/* Solve (dt = 0) and SolveDt (dt = 1) */
static void solve_stmt(Eval *ev, Stmt *s, Ast *call, int dt)
{
    PtrVec eqs = {0}, locs = {0};
    int n = call->nargs - 1;
    Unknown *u = arena_alloc((size_t)n * sizeof *u);
    if (!solve_equations(ev, call->args[0], &eqs, &locs)) {
        /* reported; the unknowns stay undefined without a second error at ODE() */
        for (int i = 0; i < n; i++)
            if (solve_unknown(ev, call->args[i + 1], &u[i]))
                u[i].e->unsolved = 1;
        return;
    }
    for (int i = 0; i < n; i++)
        if (!solve_unknown(ev, call->args[i + 1], &u[i]))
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
        ent_define(ev, e, u[i].k, x[i], s, '=', u[i].loc);
        e->solved = 1;
    }
    if (!dt)
        return;
    /* SolveDt: the derivatives of each unknown up to its declared order */
    for (int i = 0; i < n; i++) {
        Ent *e = u[i].e;
        for (int k = u[i].k + 1; k <= e->order; k++) {
            ent_undefine(ev, e, k);
            Ex *d = ev_apply_defs(ev, ex_dt(ev_apply_defs(ev, e->def[k - 1])));
            ent_define(ev, e, k, d, s, ':', u[i].loc);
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
    if (!solve_equations(ev, a->args[0], &eqs, &locs))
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
