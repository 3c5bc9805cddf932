/* eval/eval.h - runs the statements of a parsed script in order
 * (MotionGenesis is sequential): symbol table, definitions, the echo
 * transcript, and the model at the ODE statement. */
#ifndef MGC_EVAL_H
#define MGC_EVAL_H

#include <stdio.h>

#include "ast.h"
#include "model.h"

typedef enum UnitsMode { UNITS_ERROR, UNITS_WARN, UNITS_OFF } UnitsMode;

typedef struct EvalOptions {
    const char *path;           /* the script as named on the command line */
    const char *base;           /* its base name without directory and extension */
    const char *out_name;       /* -o NAME, or NULL */
    UnitsMode units;
    int units_given;            /* --units=MODE was given: no script is exempt as without units (9.6) */
    int echo;                   /* print the transcript on stdout */
    int check;                  /* compare each Solve with Kane's and Lagrange's methods */
    int eom;                    /* EOM_AUTO, EOM_DENSE, EOM_RECURSIVE (mgc --eom=) */
} EvalOptions;

/* the form of the equations of motion of ODE(Kane, unknowns) (docs/design.md, "Large systems") */
enum { EOM_AUTO, EOM_DENSE, EOM_RECURSIVE };
/* auto: the recursive form for a tree of more than this many speeds */
enum { EOM_AUTO_MIN_SPEEDS = 5 };

typedef struct EvalResult {
    Model *model;               /* NULL for a derivation (no ODE), and with runs */
    ModelRuns *runs;            /* several ODE statements (10.3), else NULL */
    Model **twins;              /* `ODE() bmi.m` after `ODE() bmi`: the same run written as its own
                                 * program in another target (10.3) */
    int ntwins;
    int errors;
} EvalResult;

EvalResult eval_program(Program *prog, const EvalOptions *opt);
/* With --echo, writes the transcript so far to standard output when mgc stops in the middle of
 * eval_program (the memory budget, base.h); nothing otherwise. */
void eval_flush_transcript(void);

/* mgc --commands: the command table (base/command_list.h), one line per name and kind:
 * NAME KIND TAG RECEIVERS COUNT ARGS USAGE, separated by tabs (docs/commands.md) */
void ev_list_commands(FILE *out);

#endif
