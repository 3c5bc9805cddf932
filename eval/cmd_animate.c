/* eval/cmd_animate.c - Animate( A, O {, X} ) (language.md 11.2): an output list for each
 * animated object, its position and orientation in A. */
#include "cmd_animate.h"

#include <string.h>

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
    int n = a->nargs;
    Ent **ent = arena_alloc((size_t)(n ? n : 1) * sizeof *ent);
    for (int i = 0; i < n; i++) {
        Ast *x = a->args[i];
        /* Animate's arguments are objects (language.md 0.2): `Animate(N, No, B)` with a constant b */
        Ent *e = x->kind == AST_NAME && !x->suffix ? ev_lookup_obj(ev, x->text) : NULL;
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
