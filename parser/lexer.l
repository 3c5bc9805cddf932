/* parser/lexer.l - the lexical structure of language.md section 0.
 *
 * Reentrant; locations are tracked in the scanner's extra data.  Lexical
 * errors are reported here (diag_error) and returned as LEXERR, which the
 * grammar cannot accept, so the statement is discarded without a second
 * message.  Statement keywords are recognised only at the start of a
 * statement, so that `Newtonian` (and every other name) is an ordinary name
 * elsewhere. */
%option reentrant bison-bridge bison-locations
%option noyywrap nounput noinput nodefault never-interactive
%option extra-type="struct LexState *"
%option prefix="mg_yy"

%top{
#include "ast.h"
#include "parse_state.h"
#include "grammar.h"
#define YYSTYPE MG_YYSTYPE
#define YYLTYPE MG_YYLTYPE
}

%{
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define YY_USER_ACTION                                                 \
    yylloc->line = yyextra->line;                                      \
    yylloc->col = yyextra->col;                                        \
    yylloc->off = yyextra->off;                                        \
    yyextra->off += (int)yyleng;                                       \
    yyextra->col += (int)yyleng;                                       \
    yylloc->end = yyextra->off;

static int tok(struct LexState *st, int t)
{
    st->at_start = (t == EOL || t == SEMI);
    if (t == '[')
        st->brackets++;
    else if (t == ']' && st->brackets > 0)
        st->brackets--;
    else if (t == EOL)
        st->brackets = 0;
    return t;
}

static void newline(struct LexState *st)
{
    st->line++;
    st->col = 1;
}

static int valid_utf8(const unsigned char *s, size_t n)
{
    for (size_t i = 0; i < n;) {
        unsigned c = s[i];
        size_t k;
        if (c == 0)
            return 0;
        if (c < 0x80) {
            i++;
            continue;
        }
        if (c >= 0xC2 && c <= 0xDF)
            k = 1;
        else if ((c & 0xF0) == 0xE0)
            k = 2;
        else if (c >= 0xF0 && c <= 0xF4)
            k = 3;
        else
            return 0;
        for (size_t j = 1; j <= k; j++)
            if (i + j >= n || (s[i + j] & 0xC0) != 0x80)
                return 0;
        i += k + 1;
    }
    return 1;
}
%}

D       [0-9]
L       [A-Za-z]
ID      {L}({L}|{D}|_)*
EXP     [eE][+-]?{D}+
NUMBER  ({D}+(\.{D}*)?{EXP}?|\.{D}+{EXP}?)

%%

[ \t\r]+                    { }
"%"[^\n]*                   {
                                if (!valid_utf8((const unsigned char *)yytext, yyleng))
                                    diag_error(*yylloc, "invalid character");
                            }
"&"[ \t\r]*("%"[^\n]*)?\n   {
                                if (!valid_utf8((const unsigned char *)yytext, yyleng))
                                    diag_error(*yylloc, "invalid character");
                                newline(yyextra);
                            }
"&"                         { diag_error(*yylloc, "'&' is only allowed at the end of a line"); return tok(yyextra, LEXERR); }
\n                          { int t = tok(yyextra, EOL); newline(yyextra); return t; }
";"                         { return tok(yyextra, yyextra->brackets > 0 ? ROWSEP : SEMI); }
":="                        { return tok(yyextra, ASSIGN2); }
"0>>"                       { return tok(yyextra, ZERODYAD); }
"1>>"                       { return tok(yyextra, UNITDYAD); }
"0>"                        { return tok(yyextra, ZEROVEC); }
({D}+\.{D}*|\.{D}+)\.({D}|\.)*           { diag_error(*yylloc, "badly formed number '%s'", yytext); return tok(yyextra, LEXERR); }
{D}+(\.{D}*)?[eE][+-]?      { diag_error(*yylloc, "badly formed number '%s'", yytext); return tok(yyextra, LEXERR); }
{NUMBER}                    {
                                errno = 0;
                                double v = strtod(yytext, NULL);
                                if (errno == ERANGE || !isfinite(v)) {
                                    diag_error(*yylloc, "number out of range");
                                    return tok(yyextra, LEXERR);
                                }
                                yylval->tok.text = arena_strndup(yytext, yyleng);
                                yylval->tok.num = v;
                                return tok(yyextra, NUM);
                            }
{ID}">>"                    { yylval->tok.text = arena_strndup(yytext, yyleng - 2); return tok(yyextra, DNAME); }
{ID}">"                     { yylval->tok.text = arena_strndup(yytext, yyleng - 1); return tok(yyextra, VNAME); }
{ID}                        {
                                yylval->tok.text = arena_strndup(yytext, yyleng);
                                if (yyextra->at_start) {
                                    Keyword k = kw_lookup(yytext);
                                    yylval->tok.kw = k;
                                    if (k == KW_ODE) return tok(yyextra, KODE);
                                    if (k == KW_SAVE) return tok(yyextra, KSAVE);
                                    if (k == KW_QUIT) return tok(yyextra, KQUIT);
                                    if (k != KW_NONE) return tok(yyextra, KEYWORD);
                                }
                                return tok(yyextra, NAME);
                            }
"'"+                        { yylval->tok.num = (double)yyleng; return tok(yyextra, QUOTES); }
">"+                        { diag_error(*yylloc, "'>' must follow a name directly (vector suffix)"); return tok(yyextra, LEXERR); }
"."/{L}                     { return tok(yyextra, DOT); }
[-+*/^()\[\]{},=:]          { return tok(yyextra, yytext[0]); }
.                           {
                                unsigned char c = (unsigned char)yytext[0];
                                if (c >= 0x80 || c < 0x20)
                                    diag_error(*yylloc, "invalid character");
                                else
                                    diag_error(*yylloc, "invalid character '%c'", c);
                                return tok(yyextra, LEXERR);
                            }
%%
