/* eval/eval_int.h - eval's internal data: entities, the symbol table, the
 * transcript.  Only the files of eval/ include this. */
#ifndef MGC_EVAL_INT_H
#define MGC_EVAL_INT_H

#include "eval.h"
#include "aba.h"
#include "mech.h"
#include "units.h"

typedef enum EntKind {
    E_CONST, E_VAR, E_SPEC, E_NAME, E_FAILED,
    E_FRAME,                    /* NewtonianFrame, RigidFrame, RigidBody (frame) */
    E_POINT,                    /* Point, Particle, No, Bo, Bcm */
    E_ARRAY,                    /* Dyn[1] = ..., Kane = System.GetDynamicsKane() */
    E_VEC,                      /* an assigned vector H> = ... */
    E_DYAD                      /* an assigned dyadic I>> = ... */
} EntKind;

typedef enum VKind { V_SCALAR, V_VECTOR, V_DYADIC, V_MATRIX, V_ARRAY, V_FRAME, V_POINT, V_SET } VKind;

/* the value of an expression: a scalar, a vector, ..., or an object */
typedef struct Val {
    VKind kind;
    Ex *s;
    Vec *v;
    Dyad *d;
    int rows, cols;             /* MATRIX: rows x cols scalars in el; ARRAY: rows elements */
    struct Val **el;
    Frame *f;
    Point *p;
    ObjSet *set;
    struct Ent *ent;            /* the named object, for messages */
} Val;

enum { MAX_ORDER = 16 };

typedef struct Ent {
    EntKind kind;
    const char *name;           /* as declared */
    Loc loc;                    /* declaration */
    int order;                  /* declared order (VAR, SPEC) */
    Sym *d[MAX_ORDER + 1];      /* d[k]: symbol of the k-th derivative (created on demand) */
    Ex *def[MAX_ORDER + 1];     /* definitions (VAR, SPEC): of x^(k); NAME: def[0] */
    int def_line[MAX_ORDER + 1];
    const char *def_text[MAX_ORDER + 1];
    /* constants */
    int has_value;
    double value;               /* SI */
    Ex *cdef;                   /* expression constant */
    Ex *init;                   /* Input k = EvaluateToNumber(expr) */
    /* dimensions (units issue): known when dim_known */
    int dim_known;
    UDim dim;
    int used;
    /* mechanics */
    Frame *frame;
    Point *point;
    int particle, body;
    Val *val;                   /* E_ARRAY (el may hold NULL for unassigned), E_VEC, E_DYAD */
    int created;                /* a name a declaration created (No, Bcm): reserved */
    int imp_order;              /* the derivative that ODE(eqs, ...) solves for, or -1 */
    int unsolved;               /* an unknown of a Solve that failed (reported there) */
    int method;                 /* ARRAY: 'K' from GetDynamicsKane, 'L' from GetDynamicsLagrange (--check) */
    RecProg *rec;               /* ARRAY from GetDynamicsKane: its recursive form (mech/aba.h), or NULL */
    Ex **rec_eqs;               /* the equations as formed (the form stands while the elements do) */
    int rec_lazy;               /* the equations were not formed: only ODE(name, ...) reads them */
    int failed_order;           /* VAR: derivatives above the declared order up to this one were reported */
    int solved;                 /* defined by Solve or SolveDt (a dependent quantity) */
    int sign;                   /* Constant b+ ('+': not negative), k- ('-': not positive), or 0 */
    const char *in_unit;        /* the unit the constant's value was last given in, or NULL */
    double in_factor;
} Ent;

typedef struct InputItem { AstItem *item; Stmt *stmt; int seen; } InputItem;   /* seen: read by an earlier ODE */
/* one SolveSetInput statement: its equations as they stood there, and the unknowns' names */
typedef struct SetInputStmt { Stmt *stmt; int n; Ex **eqs; Ast **x; } SetInputStmt;
/* an Output or OutputPlot list; or one list of an Animate statement (11.2), whose columns
 * have the names and units given here instead of their text */
typedef struct OutList { Stmt *stmt; int plot; int animate; const char **names, **units; int seen; } OutList;

typedef struct Eval {
    const EvalOptions *opt;
    Program *prog;
    long node_limit;            /* of a statement's expansion (language.md 0.12) */
    int too_large;              /* its 'expression too large' is reported */
    /* symbol table: open addressing on the case-folded name */
    Ent **tab;
    size_t tabcap, tabn;
    PtrVec ents;                /* declaration order */
    /* Input and Output lists, resolved at the ODE statement */
    PtrVec inputs;              /* InputItem* */
    PtrVec outlists;            /* OutList* */
    PtrVec setinputs;           /* SetInputStmt*, in script order */
    Stmt *ode;                  /* the (last) ODE statement, once seen */
    int animate;                /* an Animate statement was seen: NAME.in is always written */
    PtrVec runs;                /* Model* of the ODE statements before the last one (10.3) */
    PtrVec run_stmts;           /* their ODE statements */
    int multi;                  /* several ODE statements, or the last one's NAME holds a directory:
                                 * the NAMEs are the runs' table stems, not the program's name */
    PtrVec novalue;             /* Sym* already warned about: "'k' has no value" (once per name) */
    PtrVec settings;            /* the session settings warned about (once per name, 11.2) */
    int after_ode_warned;
    Loc tfinal_loc;
    int saw_tfinal;
    /* transcript */
    char *tr;
    size_t trn, trcap;
    int counter;                /* the (n) counter */
    int echoed_line;            /* last physical line echoed */
    int pending_blank;          /* the last echoed line has responses */
    int silent;                 /* the current statement ends with ';' */
    int want_tr;                /* the transcript is printed (--echo) or saved (Save) */
    Stmt *cur;
    /* generalized speeds and coordinates */
    PtrVec speeds;              /* Sym* */
    PtrVec coords;              /* Ent* */
    int speeds_set, coords_set;
    Ex *potential;              /* the last SystemPotential given to GetDynamicsLagrange */
    /* GetDynamicsKane's recursive form, for the assignment of its result */
    RecProg *pending_rec;
    Ex **pending_eqs;
    int pending_lazy;
} Eval;

/* symbol table */
enum {
    PRE_NONE,
#define PREDEFINED(id, name, flags) PRE_##id,
#include "command_list.h"
};
int  ev_predefined(const char *name);                           /* PRE_*: System, Newtonian, t, pi (0.10) */
int  ev_is_object_kind(EntKind k);
Ent *ev_lookup_in(Eval *ev, const char *name, int objects);    /* in one namespace (0.2) */
Ent *ev_lookup(Eval *ev, const char *name);                     /* a quantity, else an object */
Ent *ev_lookup_obj(Eval *ev, const char *name);                 /* an object, else a quantity */
int  ev_reserved_in(Eval *ev, const char *name, Loc loc, int objects);
Ent *ev_declare(Eval *ev, const char *name, Loc loc, EntKind kind);
int  ev_reserved(Eval *ev, const char *name, Loc loc);
Sym *ev_deriv_sym(Ent *e, int k);

/* transcript */
void tr_echo_through(Eval *ev, int line);
void tr_response(Eval *ev, const char *name, const char *value);
void tr_finish(Eval *ev);
void tr_put(Eval *ev, const char *s);

/* lowering */
typedef struct LowerCtx { int failed; int quiet_unknown; int depth, too_deep; } LowerCtx;
Ex *ev_lower(Eval *ev, Ast *a, LowerCtx *lc);
Ex *ev_apply_defs(Eval *ev, Ex *e);
int ev_numeric(Eval *ev, Ex *e, double *out, const char **missing);
Ex *ev_subst_one(Ex *e, Sym *s, Ex *v);
int ev_literal(Ex *e);                  /* only numbers, pi and functions of them */

Ex *ev_lower_number(Ast *a);
Ex *ev_lower_call(Eval *ev, Ast *a, LowerCtx *lc);
Ex *ev_lower_call_with(Eval *ev, Ast *a, Ex *first, LowerCtx *lc);
int ev_sign_ok(const Ent *e, double x);     /* x suits the sign restriction of constant e (1.3) */
int ev_const_sign(Ex *e);                   /* 1: a constant b+, -1: k-, else 0 (1.3) */
Ex *ev_name_value(Eval *ev, Ast *a, int marks, LowerCtx *lc);

/* values */
Val *ev_value(Eval *ev, Ast *a, LowerCtx *lc);
Val *ev_object_value(Eval *ev, Ast *a, LowerCtx *lc);   /* an expression where an object is meant (0.2) */
Val *val_scalar(Ex *s);
Val *val_vector(Vec *v);
const char *val_kind_name(VKind k);
char *val_text(Val *v);
Val *ev_method(Eval *ev, Ast *a, LowerCtx *lc, int stmt);
Val *ev_mech_call(Eval *ev, Ast *a, LowerCtx *lc, int stmt, int *handled);
void ev_respond(Eval *ev, const char *name, Val *v);
void ev_respond_expr(Eval *ev, const char *text, Val *v);   /* Echo, a lone expression */
int  ev_assign_mech(Eval *ev, Stmt *s, Ast *lhs, int *handled);
Ent *ev_declare_mech(Eval *ev, Keyword kw, AstItem *it);
int  ev_solve_exprs(Eval *ev, Stmt *s, Ex **eqs, Loc *locs, int n, Ast **unknowns, Loc where);

/* units */
int ev_unit(Eval *ev, AstUnit *u, UnitValue *out);

/* ODE(eqs, unknowns): the linear system A x = b; returns its size, or -1 */
int ev_implicit_system(Eval *ev, Stmt *ode, Sym ***x, Ex ***A, Ex ***b);
/* ODE(Kane, unknowns) in GetDynamicsKane's recursive form: its size, 0 (not used), -1 */
int ev_recursive_system(Eval *ev, Stmt *ode, Sym ***x, MRec **rec);

/* dimensions (dims.c) */
void dims_reset(UnitsMode m);
void dims_sum(Ast *node, int n, Ast **terms, Val **vals);   /* a chain of + and -, all its terms */
void dims_def(Loc loc, Ent *e, int k, Val *v);
void dims_eq(Loc loc, Val *l, Val *r);
void dims_kind(Loc loc, Val *v, UDim want, const char *what);
void dims_unit(Loc loc, Val *v, UDim want, const char *unit, const char *name);
void dims_angle(Loc loc, Val *v, const char *text);
void dims_same(Loc loc, const char *fn, Val *a, const char *ta, Val *b, const char *tb);
void dims_pow(Loc loc, Val *base, Val *exp, const char *text);
void dims_expect(Loc loc, Val *v, const UDim *got, UDim want, const char *who, const char *desc, const char *arg);
void dims_check(Eval *ev);
UDim dims_of(int mass, int length, int time);
const char *dims_header(Val *v);

/* the ODE statement */
void ev_input_dims(Eval *ev);

/* mgc --check (check.c) */
void ev_check_solve(Eval *ev, Ast *eqs, Ex **eqx, Sym **x, Ex **sol, int n);
void ev_check_system(Eval *ev, Ast *eqs, Sym **x, Ex **A, Ex **b, int n);
/* the recursive form (unknowns rx) against the dense A x = b of the same equations */
void ev_check_recursive(Eval *ev, const MRec *r, Sym **rx, int nr, Sym **x, Ex **A, Ex **b, int n);
void ev_check_finish(Eval *ev);
Model *ev_build_model(Eval *ev, Stmt *ode, const char *name);
int ev_program_target(Eval *ev, ModelRuns *p, Stmt **stmts);
void ev_model_dims(Eval *ev, Model *m);     /* the SI dimensions of its constants and states, again */

#endif
