/* codegen/walk.h - one walk of the Model for every target language.
 *
 * What the generated programs compute is the same in C, MATLAB/Octave and Python:
 * the state order, the constants (settable ones, then those defined by expressions,
 * then the hoisted parameters, codegen/hoist.h), the common subexpressions
 * (codegen/cse.h), the line comments naming the script, the linear solve of
 * ODE(eqs, unknowns) and the output columns with their unit factors.  The walk
 * decides all of that and hands the pieces, in order, to an emitter: a small table
 * of functions that writes them in one language (emit_c.c, emit_m.c, emit_py.c).
 * The emitter writes the program around them (the C runtime table, the .m and .py
 * drivers). */
#ifndef MGC_WALK_H
#define MGC_WALK_H

#include <stdio.h>

#include "cse.h"
#include "hoist.h"
#include "model.h"

/* the functions of a generated program */
typedef enum CgFn {
    CG_RHS,             /* dy = f(t, y) */
    CG_OUTPUT,          /* every output column, SI */
    CG_SOLVE,           /* ODE(eqs, unknowns): assemble A x = b and solve it */
    CG_JAC,             /* the Jacobian of an explicit system (C only) */
    CG_DERIVE,          /* the expression constants and parameters, once per run */
    CG_INITIAL,         /* Input values given as EvaluateToNumber(...), at start */
    CG_SETINPUT         /* SolveSetInput: residuals, term magnitudes, Jacobian (walk_setinput) */
} CgFn;

/* the arrays the functions read and write */
typedef enum CgArr {
    CG_C,               /* constants and parameters */
    CG_Y,               /* states */
    CG_DY,              /* their derivatives */
    CG_COL,             /* output columns, of every list in order */
    CG_A, CG_B,         /* the coefficient matrix (row i, column j) and right-hand side */
    CG_X,               /* the unknowns of A x = b */
    CG_JACM,            /* Jacobian entry i + j*n */
    CG_SF, CG_SMAG,     /* SolveSetInput: residual i, the largest magnitude of its terms */
    CG_SJ               /* SolveSetInput: d residual i / d unknown j (flat: i*n + j) */
} CgArr;

/* target identifiers of symbols */
typedef struct Names {
    const char *const *reserved;    /* NULL-terminated */
    const char *pi;
    Sym **syms;
    char **ids;
    int n, cap;
    int *sslot, *islot;             /* index + 1 hashed by symbol id and by identifier */
    size_t scap;
} Names;

/* the symbols a function reads; m: the (hoisted) model whose name definitions count */
/* guards: the function checks the model's guards (MGuard) before it computes anything else */
typedef struct Uses { Sym **v; int n, cap; int sign; IdSet seen; const Model *m; IdSet syms; int guards; } Uses;

typedef struct Walk Walk;

typedef struct CgEmitter {
    const ExLang *lang;
    const char *const *reserved;    /* identifiers a symbol may not take (mg_, mgrt_ never) */
    const char *pi;                 /* how the target writes pi */
    const char *indent;             /* of a function body */
    /* how elements of the arrays are written (walk_elem): array[CG_...] names each,
     * then open, index (from base), close; flat: the matrix A as one row-major index i*n + j,
     * else as two, "i, j" */
    const char *const *array;
    const char *open, *close;
    int base, flat;
    void (*fn_begin)(Walk *w, CgFn fn);
    void (*fn_end)(Walk *w, CgFn fn);
    /* statements: a local is local_kw id = value end, an assignment target = value end;
     * a comment is com_open text com_close (com_close never occurs inside it) */
    const char *local_kw, *end, *com_open, *com_close;
    /* before the assigned names: get the n unknowns of A x = b (CG_X) */
    void (*solve_call)(Walk *w, int n);
    /* phase 0: before the entries of A and b are assigned; phase 1: after, the solve of
     * A x = b into CG_X (symmetric: only the lower triangle was assigned) */
    void (*solve)(Walk *w, int n, int symmetric, int phase);
    /* a value computed once: target = text (id: also a local of that name, used: it is
     * read afterwards; note: what it is) */
    void (*store)(Walk *w, const char *id, const char *target, const char *text, const char *note, int used);
    /* ODE(eqs, unknowns) too large for one function (C, --split): assemble A and b
     * (roots: the nr entries computed, then b) and begin the solve; NULL: never */
    void (*solve_split)(Walk *w, Uses *u, Ex **roots, int nr, int symmetric);
    /* a part of a long sum or product (cse.h's CsePartFn; ctx: the Walk); NULL: a local */
    CsePartFn part;
    /* the recursive form (Model.rec): phase 0 after the locals of the solve, phase 1 after
     * the unknowns (CG_X) are assigned; a pivot id that must be positive, else singular */
    void (*rec)(Walk *w, int n, int phase);
    void (*pivot)(Walk *w, const char *id);
    /* the recursive form in several functions (C, --split); 0: not done, one function then */
    int (*rec_split)(Walk *w);
    /* a divisor d of a Solve's solution (MGuard) that must not vanish: reports `what`
     * (its text has no quotes of the target's strings) when not |d| > 1e-12 * scale */
    void (*guard)(Walk *w, const char *d, const char *scale, const char *what);
    /* SolveSetInput: the largest of |v[0]|, ..., |v[n-1]| (n >= 1) as an expression */
    const char *(*max_abs)(Walk *w, int n, const char *const *v);
} CgEmitter;

struct Walk {
    FILE *f;
    const Model *m;     /* the model with its constant parts hoisted (hoist.h) */
    const Model *orig;  /* as eval gave it */
    const CgEmitter *em;
    Names nm;
    Hoist *hs;          /* the parameters: after the constants in c */
    int njac;           /* the Jacobian's nonzero entries (explicit systems), hoisted */
    Ex **jac;
    int *jac_at;        /* i + j*n of each */
    int split_nodes;    /* model_solve in parts above this many nodes (0: never) */
    void *ctx;          /* the emitter's own */
};

void walk_init(Walk *w, FILE *f, const Model *m, const CgEmitter *em);
void walk_free(Walk *w);

const char *walk_id(Sym *s, void *names);      /* SymCNameFn over a Names */
int  walk_const_index(Walk *w, Sym *s);        /* 0-based place in c, or -1 */
/* element i of an array (of A: row i, column j) as the target writes it */
const char *walk_elem(const Walk *w, CgArr a, int i, int j);
int  walk_count_derived(const Model *m);
int  walk_count_cols(const Model *m);
int  walk_symmetric(const Model *m);           /* A of ODE(eqs, unknowns) is symmetric */

int  uses_has(Uses *u, Sym *s);
void uses_add(Uses *u, Sym *s);
void uses_scan(Uses *u, Ex *e);
void uses_free(Uses *u);
/* the function checks the model's guards: their symbols are used */
void uses_guards(Uses *u);

/* the statements every target writes the same way, from the CgEmitter's syntax */
void walk_comment_to(const Walk *w, FILE *f, const char *indent, int line, const char *text);
void walk_comment(Walk *w, const char *indent, int line, const char *text);
/* a local id = from, with an optional trailing note */
void walk_decl(Walk *w, const char *id, const char *from, const char *note);
/* target = text; line > 0: a trailing comment naming the script line and note */
void walk_assign(Walk *w, const char *target, const char *text, int line, const char *note);
/* the common subexpression number k (cse.h's CseLocalFn; ctx: the Walk) */
const char *walk_local(void *ctx, FILE *f, const char *indent, int k, const char *text);

/* the common subexpressions of a function that prints the assigned names it uses
 * (in order) and then the n roots */
Cse *walk_plan(Walk *w, Uses *u, int n, Ex **roots);
/* the common subexpressions of a function that prints the n roots with the symbols named
 * by name(sym, ctx) (the functions run once: derive, initial) */
Cse *walk_plan_syms(Walk *w, SymCNameFn name, void *ctx, int n, Ex **roots);
/* the locals a function reads (constants, parameters, with_states: states) */
void walk_declare(Walk *w, Uses *u, int with_states);
/* walk_declare, the unknowns of A x = b, then the assigned names, in order */
void walk_prologue(Walk *w, Uses *u, int with_states, Cse *cs);

/* The quantities a run reads, in the order of the quantity tables of 10.4 and 10.6: the
 * settable constants (arr CG_C, index k), the initial values (CG_Y, index i), then the
 * integration parameters (index -1); value NAN when the script gives none. */
typedef void (*CgQuantityFn)(Walk *w, const char *desc, const char *name, const char *unit, double value,
                             CgArr arr, int index);
void walk_quantities(Walk *w, CgQuantityFn row);
/* a double as a literal of the target (%.17g; its spelling of NaN and infinities) */
const char *walk_double(const Walk *w, double v);
/* s on one line: line breaks as blanks */
const char *walk_one_line(const char *s);

/* A run of a program of several ODE statements (10.3): the definitions of the names as they
 * stood at its ODE statement, while its functions are written (walk_run_end puts them back) */
Ex **walk_run_begin(const Model *m);
void walk_run_end(const Model *m, Ex **saved);
/* the reserved identifiers and, for each of nrun runs, "run<k>_" followed by each of fns */
const char *const *walk_run_reserved(const char *const *reserved, int nrun, const char *const *fns);

/* the functions; each returns 0 when the model has none (nothing written) */
int walk_derive(Walk *w);
int walk_initial(Walk *w);
int walk_solve(Walk *w);
int walk_rhs(Walk *w);
int walk_output(Walk *w);
/* SolveSetInput (language.md 10.7): the function of its residuals mg_f (CG_SF), the largest
 * magnitude of each one's terms mg_mag (CG_SMAG) and their Jacobian mg_J (CG_SJ) with respect
 * to the unknowns, from the model's constants and states, for each target's Newton's method */
int walk_setinput(Walk *w);
/* where SolveSetInput's unknown j lives: *arr = CG_C (a constant) or CG_Y (an initial value),
 * and its 0-based index there */
int walk_setinput_slot(Walk *w, int j, CgArr *arr);

#endif
