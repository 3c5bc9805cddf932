/* runtime/mgrt.h - libmgrt, the run-time library linked into every program mgc generates.
 *
 * A generated NAME.c describes its model with one constant `mgrt_model` and
 * calls `mgrt_main(argc, argv, &model)` from main(). libmgrt owns everything
 * else: the command line (language.md 10.5), CVODE (Adams + fixed-point by
 * default, BDF + Newton + dense on `--method bdf`), the print times, the
 * NAME.k tables in the exact format of language.md 10.4, the NAME.k.plt
 * scripts and gnuplot, and the reports of run-time failures.
 *
 * All values that cross this interface are SI (radians for angles).
 */
#ifndef MGRT_H
#define MGRT_H

#define MGRT_VERSION "0.1"

/* The parts of a long sum or product in a generated function stay functions of their own
 * (gcc would inline each, called once, back into one function that takes minutes to compile) */
#if defined(__GNUC__)
#define MGRT_NOINLINE __attribute__((noinline))
#else
#define MGRT_NOINLINE
#endif

/* A named value the user can see and override with --set: a constant, or the
 * initial value of a state ("theta'"). */
typedef struct mgrt_var {
    const char *name;          /* as the user spells it: "G", "r", "theta'" */
    const char *dim;           /* SI dimension string ("m/s", "noUnits"), or NULL when unknown */
    double value;              /* SI default; NAN when the script gave none (must come from --set) */
} mgrt_var;

/* One Output or OutputPlot list: it becomes NAME.k. */
typedef struct mgrt_list {
    int ncol;
    int first;                 /* index of its first column in the array written by `output` */
    int plot;                  /* 1 for OutputPlot: write NAME.k.plt and run gnuplot */
    const char *const *names;  /* header line 3: column texts ("t", "x", "r*cos(theta)") */
    const char *const *units;  /* header line 4, without parentheses ("km", "noUnits", "UNITS") */
    const double *factors;     /* printed value = SI value / factor */
} mgrt_list;

/* Called by the model functions when they cannot continue (singular matrix,
 * ...): records the reason; the function then returns a negative value. */
void mgrt_fail(const char *reason);

typedef struct mgrt_model {
    const char *name;          /* program and file stem: "orbit" */
    const char *source;        /* script base name, for --help: "orbit.mg" */

    int nconst;                /* settable constants */
    const mgrt_var *consts;
    int nderived;              /* constants computed from the settable ones (Constant wn = sqrt(k/m)) */
    /* c has nconst + nderived slots; fill c[nconst ..] from c[0 .. nconst-1].
     * May be NULL when nderived == 0. Returns 0, or <0 after mgrt_fail(). */
    int (*derive)(double *c);

    int nstate;                /* the state vector of language.md 1.4, in its order */
    const mgrt_var *states;    /* names and initial values */

    /* dy = f(t, y); 0 ok, > 0 recoverable (CVODE retries a smaller step), < 0 after mgrt_fail() */
    int (*rhs)(double t, const double *y, double *dy, const double *c);
    /* optional dense Jacobian, column-major, jac[i + j*nstate] = d dy_i / d y_j; NULL: none */
    int (*jac)(double t, const double *y, double *jac, const double *c);

    /* every column of every list, in SI, into cols[0 .. ncols-1] (list k starts at lists[k].first) */
    int ncols;
    int (*output)(double t, const double *y, const double *c, double *cols);
    int nlist;
    const mgrt_list *lists;

    /* integration parameters, SI; a NAN tFinal means the script gave none */
    double tInitial, tFinal, tStep, absError, relError;

    /* Input values given as EvaluateToNumber(expr) (language.md 7.7): computed
     * when the program starts, after --set and derive, from the constants and
     * the other initial values.  May be NULL.  Returns 0, or <0 after mgrt_fail(). */
    int (*initial)(double *c, double *y);

    /* sign restrictions of the constants (Constant b+, k-), NULL when there are none:
     * 1 must not be negative, -1 must not be positive, 0 any; --set refuses the wrong sign */
    const signed char *const_signs;
    /* SolveSetInput (language.md 10.7), NULL when the script has none */
    const struct mgrt_setinput *setinput;
    /* what NAME.in (10.4) needs: the units the script gave the values in; NULL for none */
    const struct mgrt_record *record;
    /* A SolveSetInput that a later `Input x := ...` of a listed name ended (10.7), NULL when
     * none (n entries, in setinput's order): unknown j with a setinput_guess[j] that is not NAN
     * starts from it (unless --set gives it a value), and keeps the value the run gives it (its
     * Input value, or --set's) when setinput_keep[j] or when --set gives it one; the others end
     * at the solution */
    const double *setinput_guess;
    const unsigned char *setinput_keep;
} mgrt_model;

/* SolveSetInput( eqs, x1 = guess1, ... ): the damped least-squares solve of language.md 10.7
 * (numeric/lm.h) of eqs = 0 for n unknowns, each a settable constant or an initial value, at the
 * start of each run after --set, before the Input values computed at start.  Derived constants
 * are computed again at every point the equations are evaluated at. */
typedef struct mgrt_setinput {
    int n;                     /* equations = unknowns */
    const int *slots;          /* unknown j is c[slots[j]] when slots[j] < nconst, else y[slots[j] - nconst] */
    /* f[i] = eq_i, J[i*n + j] = d eq_i / d x_j, mag[i] = the largest magnitude among eq_i's terms;
     * 0, or < 0 after mgrt_fail() */
    int (*eval)(const double *c, const double *y, double *f, double *J, double *mag);
} mgrt_setinput;

/* The record of the inputs NAME.in (10.4): each value in the unit the script gave it. */
typedef struct mgrt_record {
    int always;                /* 1 when the script has Animate: written without --record */
    const char *const *const_units;   /* nconst entries; NULL entry: given without a unit ("UNITS") */
    const double *const_factors;      /* printed value = SI value / factor */
    const char *const *state_units;   /* nstate */
    const double *state_factors;
    const char *const *param_units;   /* tInitial, tFinal, tStep */
    const double *param_factors;
} mgrt_record;

/* Solve A x = b in place (b becomes x) by LU decomposition with partial
 * pivoting; A is n x n, row-major, and is overwritten.  Returns 0, or -1 when
 * the matrix is singular (a pivot below 1e-14 times the largest entry). */
int mgrt_lu_solve(int n, double *A, double *b);

/* The solve of ODE(eqs, unknowns) at every evaluation.  A (row-major, overwritten) is
 * symmetric when `symmetric` is 1 (a mass matrix), and symmetric with only its lower
 * triangle and diagonal filled when it is 2 (the upper triangle is copied from it first):
 * Cholesky is tried first, LU with scaled partial pivoting when it fails.  ref[n] holds each row's largest entry at the first
 * call (zero-initialised by the caller: it is filled then); a pivot below 1e-10 of its
 * row's reference makes the matrix singular, so a matrix that degenerates during the run
 * is reported instead of dividing by a vanishing pivot.  0, or -1 when singular. */
int mgrt_linear_solve(int n, double *A, double *b, double *ref, int symmetric);

/* Run the program: parse argv, integrate, write the files. Returns the exit
 * status (0 success, 1 integration failure, 2 usage error or missing values). */
int mgrt_main(int argc, char **argv, const mgrt_model *model);

/* The same for a script of several ODE statements (language.md 10.3): one program, named
 * `program`, that performs the runs in order (each model's name is its ODE statement's NAME,
 * which may hold a relative directory), or only the one of `--run NAME`. */
int mgrt_main_runs(int argc, char **argv, const char *program, int nrun, const mgrt_model *const *runs);

#endif
