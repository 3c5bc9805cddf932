/* eval/symtab.c - the symbol table (language.md 0.2: two namespaces, objects and quantities,
 * each case-insensitive; declaration order kept apart from the hash table), the predefined and
 * reserved names, the symbols of derivatives. */
#include "symtab.h"

#include <string.h>

/* The next derivative of a variable's or specified's symbol (for Dt). */
Sym *ev_deriv_sym(Ent *e, int k)
{
    if (k > MAX_ORDER)
        k = MAX_ORDER;
    if (!e->d[k]) {
        char *name = arena_alloc(strlen(e->name) + (size_t)k + 1);
        strcpy(name, e->name);
        memset(name + strlen(e->name), '\'', (size_t)k);
        Sym *s = sym_new(name, e->kind == E_SPEC ? SYM_SPEC : SYM_VAR, k, e->d[0]);
        s->user = e;
        e->d[k] = s;
        if (k > 0 && e->d[k - 1])
            e->d[k - 1]->deriv = s;
    }
    return e->d[k];
}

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

/* reserved: a keyword; t and pi among quantities (0.3: RigidFrame T is valid), System among
 * objects (a quantity may be called `system`), Newtonian in both */
int ev_reserved_in(Eval *ev, const char *name, Loc loc, int objects)
{
    (void)ev;
    const Cmd *pre = cmd_find(name, CK_NAME);
    int bad = kw_lookup(name) != KW_NONE ||
              (pre && (objects ? (pre->flags & (CMD_BOTH | CMD_OBJECTS)) != 0 : !(pre->flags & CMD_OBJECTS)));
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
void ev_mark_failed(Eval *ev, const char *name, Loc loc)
{
    if (!ev_lookup_in(ev, name, 0)) {
        Ent *e = ev_declare(ev, name, loc, E_FAILED);
        (void)e;
    }
}

Sym *ev_deriv_hook(Sym *s)
{
    Ent *e = s->user;
    if (!e || s->order >= MAX_ORDER)
        return NULL;
    return ev_deriv_sym(e, s->order + 1);
}

/* ---- responses ---- */

const char *ev_marks_name(Ent *e, int k)
{
    return ev_deriv_sym(e, k)->name;
}

int ev_sign_ok(const Ent *e, double x)
{
    return !(e->sign == '+' && x < 0) && !(e->sign == '-' && x > 0);
}
