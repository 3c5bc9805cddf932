/* parser/parse_state.h - state shared by the scanner and the parser. */
#ifndef MGC_PARSE_STATE_H
#define MGC_PARSE_STATE_H

#include "ast.h"

struct LexState {
    int line, col, off;
    int at_start;                   /* next name is at the start of a statement */
    int brackets;                   /* depth of '[' (';' separates rows inside) */
    int parens;                     /* depth of '(' (language.md 0.12: at most 10000) */
};

typedef struct TokVal {
    const char *text;
    double num;
    Keyword kw;
} TokVal;

typedef struct ParseCtx {
    Program *prog;
    int quit;                       /* Quit seen: ignore the rest */
    int lexerr;                     /* the last token was a lexical error (already reported) */
} ParseCtx;

#endif
