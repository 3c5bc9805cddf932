/* eval/model.h - what eval hands to codegen: the ODE system as it stands at
 * the ODE statement, every name resolved, every value in SI. */
#ifndef MGC_MODEL_H
#define MGC_MODEL_H

#include "expr.h"

typedef struct MConst {
    Sym *sym;
    int has_value;
    double value;               /* SI */
    Ex *def;                    /* an expression constant: computed once from the others */
    const char *dim;            /* SI dimension string, or NULL when unknown */
    int line;                   /* declaration line */
    Ex *init;                   /* Input k = EvaluateToNumber(expr): computed at start */
    int sign;                   /* Constant b+ ('+'), k- ('-'), or 0 */
    const char *in_unit;        /* the unit the script gave its value in (NAME.in), NULL: none */
    double in_factor;           /* its SI factor (1 without a unit) */
} MConst;

typedef struct MState {
    Sym *sym;                   /* x, x', ... */
    int has_value;
    double value;               /* initial value, SI */
    const char *dim;
    Ex *rate;                   /* its time derivative, in states, constants, t and names */
    int rate_line;              /* line of the equation that defines the rate (0: the next state) */
    const char *rate_text;      /* that statement as written, for the comment in the C */
    Ex *init;                   /* Input x = EvaluateToNumber(expr): computed at start */
    int decl_line;              /* the variable's declaration */
    const char *in_unit;        /* the unit of its Input value (NAME.in), NULL: none */
    double in_factor;
} MState;

typedef struct MName {          /* an assigned quantity the program computes */
    Sym *sym;
    Ex *def;
    int line;
    const char *text;
} MName;

typedef struct MColumn {
    Ex *expr;
    const char *header;         /* column text, blanks removed */
    const char *unit;           /* unit text for the header, without parentheses */
    double factor;              /* printed = SI / factor */
    int line;
} MColumn;

typedef struct MList {
    int plot;
    int ncol;
    MColumn *cols;
} MList;

/* SolveSetInput( eqs, x1 = guess1, ... ) (language.md 10.7): eqs = 0 solved at the start of
 * each run for the initial values or constants x (states' and constants' symbols) */
typedef struct MSetInput {
    int n;
    Ex **eqs;                   /* in constants, states and t */
    Sym **x;
    int line;                   /* the (last) SolveSetInput statement */
    const char *text;
    /* A solve that a later `Input x := ...` of a listed name ended (10.7): replay[j] marks the
     * unknowns of such a statement, which start from guess[j] (SI: the values the last run that
     * solved it started from) and, when keep[j] (the re-set names), end at the value this run
     * gives them; NULL when no unknown is replayed */
    char *replay, *keep;
    double *guess;
} MSetInput;

/* ODE(Kane, unknowns) for a tree of bodies, in its recursive form (mgc --eom, mech/aba.h):
 * the articulated-body algorithm as steps computed in order, each a local of the solve,
 * then the unknowns' values */
typedef struct MRec {
    int n;
    Sym **sym;                  /* step k is the local sym[k] = def[k] */
    Ex **def;                   /* in constants, states, t, assigned names and earlier steps */
    const char **note;          /* a comment before step k, or NULL */
    char *pivot;                /* pivot[k]: a joint's pivot, which must be positive */
    int *seg;                   /* seg[k]: the steps of one body in one pass have one number */
    const char **segname;       /* and that body's name */
    Ex **x;                     /* x[i]: the value of the unknown imp_x[i] */
    int nbody, njoint;
} MRec;

/* a divisor of a Solve's solution (eval/solve.h SolveGuard) that the model computes: the
 * right-hand side and the output function report `what` when |d| <= 1e-12 * scale */
typedef struct MGuard {
    Ex *d, *scale;
    int line;                   /* the Solve statement */
    const char *what;
} MGuard;

typedef struct Model {
    const char *name;           /* program stem */
    const char *source;         /* script base name ("orbit.mg") */
    int ode_line;               /* its ODE statement (0: none written) */
    int c_only;                 /* ODE() NAME.c: write the C file only */
    LangId target;              /* the program's language: NAME.c (LANG_C), NAME.m, NAME.py */
    int nconst;
    MConst *consts;
    int nstate;
    MState *states;
    int nname;
    MName *names;               /* in dependency order */
    int nlist;
    MList *lists;
    double tInitial, tFinal, tStep, absError, relError;
    int has_tFinal, has_tStep;
    const char *param_unit[3];  /* units the script gave tInitial, tFinal, tStep in (NULL: none) */
    double param_factor[3];
    int record;                 /* the script has an Animate statement: NAME.in is always written */
    /* ODE(eqs, unknowns): A x = b, solved numerically at every evaluation */
    int nimp;
    Sym **imp_x;                /* the unknowns (highest derivatives, algebraic variables) */
    Ex **imp_A;                 /* nimp x nimp, row-major */
    Ex **imp_b;
    int imp_line;
    const char *imp_text;
    MRec *rec;                  /* not NULL: the unknowns by the recursive form (imp_A, imp_b NULL) */
    MSetInput *setinput;        /* NULL when the script has no SolveSetInput before this ODE */
    int nguard;
    MGuard *guards;             /* the divisors of the Solve statements that the model computes */
} Model;

/* A script of several ODE statements (language.md 10.3), or one whose NAME holds a directory:
 * one program, named after the file, that performs the runs in order.  Each run's model has
 * the NAME of its ODE statement as its name (the stem of its tables). */
typedef struct ModelRuns {
    const char *name;           /* program stem: the file's base name, or -o NAME */
    const char *source;
    int c_only;
    LangId target;              /* of every run: the NAMEs' extension, or -o NAME.m / NAME.py */
    int nrun;
    Model **runs;
} ModelRuns;

#endif
