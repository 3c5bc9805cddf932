/* base/commands.h - what the rows of the command table (base/command_list.h) are made of:
 * the kinds of rows, their tags, the receivers a method accepts and the flags.
 *
 * The table is below every stage that needs it: the parser takes the statement keywords
 * from it (parser/ast.h), sym/ the math functions and their names in each target
 * (sym/expr.h), eval/ everything, with the handlers bound (eval/cmd_table.c), and
 * `mgc --commands` lists it.  docs/design.md ("The command table") says how a command is
 * added; docs/commands.md gives the listing's format and the notation of the ARGS column. */
#ifndef MGC_COMMANDS_H
#define MGC_COMMANDS_H

#include <stdio.h>

/* what a row is, by the macro that writes it */
typedef enum CmdKind {
    CK_KEYWORD,                 /* KEYWORD: a statement keyword, `Constant a, b` */
    CK_STATEMENT,               /* STATEMENT: a command written as a statement, `Solve( eqs, x )` */
    CK_METHOD,                  /* METHOD: `Receiver.Name( args )` */
    CK_FUNCTION,                /* FUNCTION: `Name( args )`, arguments of any kind (vectors, frames, ...) */
    CK_SCALAR,                  /* SCALAR: `Name( args )`, scalar arguments, a scalar result */
    CK_MATH,                    /* MATH, MATH_AS: a math function of language.md section 8 */
    CK_SETTING,                 /* SETTING: a session setting of MotionGenesis (11.2) */
    CK_NAME                     /* PREDEFINED: a predefined name (0.10) */
} CmdKind;

/* what mgc does with it */
typedef enum CmdTag {
    TAG_CORE,                   /* implemented */
    TAG_LATER,                  /* `'NAME' is not supported by this version of mgc` */
    TAG_IGNORED                 /* accepted, with a warning (11.2) */
} CmdTag;

/* the receivers a METHOD accepts (a set of these bits) */
enum {
    RV_FRAME = 1,               /* a frame that is not a body (N, RigidFrame) */
    RV_BODY = 2,                /* a RigidBody */
    RV_POINT = 4,               /* a point that is not a particle (Point, No, Bcm) */
    RV_PARTICLE = 8,            /* a Particle */
    RV_SYSTEM = 16,             /* System or System(...) */
    RV_FRAMES = RV_FRAME | RV_BODY,
    RV_POINTS = RV_POINT | RV_PARTICLE,
    RV_MASSES = RV_BODY | RV_PARTICLE | RV_SYSTEM,
    RV_OBJECTS = RV_FRAMES | RV_POINTS
};
/* each receiver: its bit, its word in `mgc --commands`, its text in messages */
#define CMD_RECEIVERS(R)                                                                           \
    R(RV_FRAME, "frame", "a frame") R(RV_BODY, "body", "a rigid body") R(RV_POINT, "point", "a point") \
    R(RV_PARTICLE, "particle", "a particle") R(RV_SYSTEM, "system", "System")

/* the argument count of a row: lo..hi, checked before the handler runs; lo < 0: the handler
 * checks it; hi CMD_MANY: any number from lo on */
enum { CMD_MANY = 0x7fffffff };

/* flags */
enum {
    CMD_NO_N = 1 << 0,          /* needs no NewtonianFrame (mass and inertia, language.md 1.1) */
    CMD_OWN_RECV = 1 << 1,      /* METHOD: the handler explains a receiver it does not accept */
    CMD_RAW_ARGS = 1 << 2,      /* SCALAR: the handler reads the arguments itself */
    CMD_COUNT_SELECTS = 1 << 3, /* FUNCTION: the row is only for lo..hi arguments (else the SCALAR row) */
    CMD_REDEFINES = 1 << 4,     /* as a statement with a name as its first argument, the result
                                 * replaces the name's definition (Expand, 7.9) */
    CMD_EOM_KANE = 1 << 5,      /* the value is Kane's equations of motion (one response per element) */
    CMD_EOM_LAGRANGE = 1 << 6,  /* the value is Lagrange's equations of motion (likewise) */
    CMD_AT_INPUT = 1 << 7,      /* `Input x = Name( expr )` computes it when the program starts (10.1) */
    CMD_SIGNS = 1 << 8,         /* KEYWORD: its items may carry a sign, `Constant b+` (1.3) */
    CMD_KW_CALL = 1 << 9,       /* KEYWORD: followed by '(' it is the STATEMENT of the same name */
    CMD_WORDS = 1 << 10,        /* the words after the name up to the end of the line are skipped,
                                 * `SetWorkingDirectory C:\Homework3` (11.2) */
    CMD_BOTH = 1 << 11,         /* PREDEFINED: reserved among objects too (0.2, 0.3) */
    CMD_OBJECTS = 1 << 12,      /* PREDEFINED: reserved among objects only: a quantity may be
                                 * called `system` (0.3) */
    CMD_KW_WORD = 1 << 13       /* KEYWORD: a keyword only when a word follows it (`Code ODE()`) */
};

/* ---- the ids that rows give ---- */

/* the statement keywords (the parser's token values): KEYWORD rows */
typedef enum Keyword {
    KW_NONE,
#define KEYWORD(id, name, args, fn, flags) KW_##id,
#include "command_list.h"
    KW_COUNT
} Keyword;

/* the math functions kept as expression nodes (sym/): MATH rows.  sqrt, Squared and the
 * *Degrees functions are rewritten into these and powers when they are built. */
typedef enum FnId {
#define MATH(id, name, arity, args, cname, mname, pyname) FN_##id,
#include "command_list.h"
    FN_COUNT
} FnId;

/* the predefined names (eval/): PREDEFINED rows */
enum {
    PRE_NONE,
#define PREDEFINED(id, name, flags) PRE_##id,
#include "command_list.h"
};

/* the variants of eval's shared handlers (the variant column) */
enum { ROT_X = 0, ROT_Y = 1, ROT_Z = 2, ROT_SEQ = 3, ROT_AXIS = 3, ROT_NEG = 4, ROT_MATRIX = 8, ROT_EULER = 16 };  /* cmd_rotate; ROT_EULER: cmd_rotation_ode */
enum { KIN_VEL = 1, KIN_ACC = 2 };                      /* cmd_angular, cmd_set_velocity */
enum { TR_TRANSLATE, TR_SETPOS, TR_POSVEL };           /* cmd_translate */
enum { LIN_01, LIN_0, LIN_1, LIN_TAYLOR };              /* cmd_linearize: Linearize, 0, 1, GetTaylorSeries */
enum {                                                  /* cmd_set_getter */
    GET_MASS, GET_KINETIC_ENERGY, GET_LINEAR_MOMENTUM, GET_ANGULAR_MOMENTUM, GET_CM_POSITION,
    GET_GRAVITY_POTENTIAL, GET_POWER, GET_DYNAMICS, GET_RESULTANT_FORCE, GET_RESULTANT_MOMENT,
    GET_RESULTANT_TORQUE, GET_STATICS
};
enum { GEN_FORCE, GEN_EFFECTIVE, GEN_STATICS };          /* cmd_generalized */

/* ---- the rows (base/commands.c), without their handlers (eval/cmd_table.c binds them) ---- */

typedef struct Cmd {
    const char *name;
    CmdKind kind;
    CmdTag tag;
    unsigned recv;              /* METHOD: the receivers it accepts (RV_*) */
    int lo, hi;                 /* argument count, checked before the handler; lo < 0: the handler checks */
    const char *args;           /* the kinds of the arguments (mgc --commands) */
    const char *usage;          /* the message "Name expects <usage>" for a wrong count */
    int variant;                /* a choice within a handler; KEYWORD: its Keyword; MATH: its FnId;
                                 * PREDEFINED: its PRE_* */
    unsigned flags;             /* CMD_* */
    const char *what;           /* getters of 7.8: what a massless member of System(...) has none of */
    const char *why;            /* after "'P' is a point; " for a receiver not in recv (%s: the command) */
} Cmd;

/* the statements of Autolev 4.1 only (AUTOLEV rows, language.md 12) */
enum { AL_WORD = 1, AL_CALL = 2 };
typedef struct AutolevRow { const char *name; int form; } AutolevRow;
extern const AutolevRow autolev_rows[];     /* ended by a NULL name */
/* form (AL_WORD or AL_CALL) if name is an Autolev-only statement of that form, else 0 */
int autolev_form(const char *name, int form);

extern const Cmd cmd_rows[];    /* in the order of base/command_list.h, ended by a NULL name */
enum { CMD_NROWS =
#define KEYWORD(id, name, args, fn, flags) +1
#define STATEMENT(name, lo, hi, args, tag, fn, variant, flags, usage) +1
#define METHOD(name, recv, lo, hi, args, tag, fn, variant, flags, usage, what, why) +1
#define FUNCTION(name, lo, hi, args, tag, fn, variant, flags, usage) +1
#define SCALAR(name, lo, hi, args, tag, fn, variant, flags) +1
#define MATH(id, name, arity, args, cname, mname, pyname) +1
#define MATH_AS(name, arity, args, fn, variant) +1
#define SETTING(name) +1
#define PREDEFINED(id, name, flags) +1
#include "command_list.h"
};

/* the CORE row of name written as kind, or NULL (names compare without case) */
const Cmd *cmd_find(const char *name, CmdKind kind);
/* the first row of this name, of any kind and tag, or NULL */
const Cmd *cmd_named(const char *name);
/* the first row of this name with this tag (LATER, IGNORED), or NULL */
const Cmd *cmd_tagged(const char *name, CmdTag tag);
/* the row of a statement keyword */
const Cmd *cmd_keyword(Keyword kw);
/* "a frame, a rigid body or System", for messages */
const char *cmd_receivers_text(unsigned recv);
/* mgc --commands: the table, one line per name and kind (docs/commands.md) */
void cmd_print_table(FILE *out);

#endif
