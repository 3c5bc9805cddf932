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
    CMD_BOTH = 1 << 11          /* PREDEFINED: reserved among objects too (0.2, 0.3) */
};

#endif
