/* parser/ast.h - the syntax tree that the parser builds and eval/ consumes.
 *
 * The grammar is deliberately general (language.md: "the grammar accepts every
 * statement form"): a statement is a keyword with an item list, an assignment,
 * an expression, ODE, Save or Quit.  Meaning is given by eval/.
 */
#ifndef MGC_AST_H
#define MGC_AST_H

#include "commands.h"
#include "diag.h"

typedef enum AstKind {
    AST_NUM,        /* text, num */
    AST_NAME,       /* text, suffix 0 (scalar), 1 (x>), 2 (x>>) */
    AST_ZEROVEC,    /* 0>  */
    AST_ZERODYAD,   /* 0>> */
    AST_UNITDYAD,   /* 1>> */
    AST_NEG,        /* -a */
    AST_POS,        /* +a */
    AST_BIN,        /* a op b, op one of + - * / ^ */
    AST_MARK,       /* a with `marks` derivative marks */
    AST_CALL,       /* name(args) */
    AST_METHOD,     /* a.name(args) */
    AST_INDEX,      /* a[args] */
    AST_RANGE,      /* name{lo:hi} (and {n}); a = the name, args = bounds (2 per dimension) */
    AST_MATRIX,     /* [rows]: args = rows, each an AST_ROW */
    AST_ROW,        /* args = elements */
    AST_EQ,         /* a = b (op '=') or a := b (op ':'), inside call arguments */
    AST_SPAN,       /* a:b (a, b) or ':' alone (a, b NULL), inside call arguments and indices; name_loc: the ':' */
    AST_UNIT        /* a followed by a unit */
} AstKind;

typedef enum UnitKind { UN_NAME, UN_ONE, UN_MUL, UN_DIV, UN_POW } UnitKind;

typedef struct AstUnit {
    UnitKind kind;
    Loc loc;
    const char *name;               /* UN_NAME */
    struct AstUnit *a, *b;          /* UN_MUL, UN_DIV: a op b; UN_POW: a ^ (num/den) */
    int num, den;
} AstUnit;

typedef struct Ast {
    AstKind kind;
    Loc loc;                        /* whole range of the expression */
    const char *text;               /* NUM, NAME: the token; CALL/METHOD: function name */
    Loc name_loc;                   /* CALL/METHOD: the name; EQ: the '=' */
    int suffix;                     /* NAME */
    int op;                         /* BIN, EQ */
    int marks;                      /* MARK */
    double num;                     /* NUM */
    struct Ast *a, *b;
    struct Ast **args;
    int nargs;
    AstUnit *unit;                  /* UNIT */
} Ast;

typedef enum StmtKind {
    ST_KEYWORD,     /* kw items */
    ST_ASSIGN,      /* lhs = rhs (op '='), lhs := rhs (op ':'), lhs += rhs (op '+', '-', '*', '/') */
    ST_EXPR,        /* a lone expression (a call is an expression) */
    ST_ODE,         /* ODE(args) stem */
    ST_SAVE,        /* Save stem */
    ST_QUIT
} StmtKind;

/* Statement keywords (recognised only at the start of a statement): the KEYWORD rows of the
 * command table (Keyword, base/commands.h). */
const char *kw_name(Keyword k);
Keyword kw_lookup(const char *text);           /* case-insensitive; KW_NONE if not a keyword */
int kw_call_form(Keyword k);                   /* followed by '(' it is a call (SetUnitSystem) */
int kw_word_form(Keyword k);                   /* a keyword only before a word (Code, 11.2) */
int kw_skips_words(const char *name);          /* the words after it are skipped (Help, 11.2) */

/* One item of a keyword statement: `expr [= expr] [unit]`. */
typedef struct AstItem {
    Loc loc;
    Ast *target;                    /* NAME, MARK, RANGE, CALL (Point P(B)), or any expression (Output) */
    Ast *value;                     /* after '=' (NULL if none) */
    Loc eq_loc;                     /* the '=' */
    AstUnit *unit;                  /* NULL if none */
    int comma_before;               /* 0 when the item follows the previous one without ',' */
    int sign;                       /* '+' or '-' after the name (Constant b+, k-), else 0 */
    Loc sign_loc;
} AstItem;

typedef struct Stmt {
    StmtKind kind;
    Loc loc;                        /* first token .. last token */
    int silent;                     /* ended by ';' */
    int line;                       /* physical line of the first token */
    Keyword kw;                     /* ST_KEYWORD, ST_ODE, ST_SAVE */
    Loc kw_loc;
    AstItem **items;                /* ST_KEYWORD */
    int nitems;
    Ast *lhs, *rhs;                 /* ST_ASSIGN (op '=' or ':'); ST_EXPR uses rhs */
    int op;
    Loc op_loc;
    Ast **args;                     /* ST_ODE */
    int nargs;
    const char *stem;               /* ST_ODE, ST_SAVE: the file name as written (NULL if none) */
    Loc stem_loc;
} Stmt;

typedef struct Program {
    Stmt **stmts;
    int nstmts;
    int quit_line;                  /* line of Quit, or 0 */
    /* the names an unknown statement would have declared or given (`RigidFrme R, S`: R and S),
     * failed names from that line on (language.md, "Diagnostics") */
    const char **failed_names;
    Loc *failed_locs;
    int nfailed;
    /* every unit name written (`kg` of `kg*m^2`), for the no-units rule of language.md 9.6 */
    const AstUnit **units;
    int nunits, capunits;
} Program;

/* Constructors used by the grammar actions (arena-allocated). */
Ast *ast_new(AstKind kind, Loc loc);
Ast *ast_bin(int op, Ast *a, Ast *b);
Ast *ast_un(AstKind kind, Loc loc, Ast *a);
void ast_add_arg(Ast *call, Ast *arg);
AstUnit *ast_unit(UnitKind kind, Loc loc, AstUnit *a, AstUnit *b);
Loc loc_span(Loc a, Loc b);

/* Parse a whole file: returns the program (statements that parsed) and reports
 * syntax errors through diag. */
Program *parse_file(const char *filename, const char *text, size_t len);

/* Text of an expression as typed, with its blanks removed (for Echo and headers). */
char *ast_source_text(Loc loc);
/* Text as typed (continuations joined), for comments in the generated C. */
char *ast_source_raw(Loc loc);

#endif
