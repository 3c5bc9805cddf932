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
    st->at_start = (t == EOL || t == SEMI || t == KCODE);     /* `Code ODE()`: ODE is a keyword */
    if (t == '[')
        st->brackets++;
    else if (t == ']' && st->brackets > 0)
        st->brackets--;
    else if (t == EOL) {
        st->brackets = 0;
        st->parens = 0;
    }
    return t;
}

/* A name, or a statement keyword at the start of a statement.  `SetUnitSystem( kg, m, s )`
 * with parentheses (before_paren) is a call, handled by eval like the keyword form; `Code` is
 * a keyword only before a word (before_word: `Code ODE() NAME`, 11.2), else a name. */
static int id_token(struct LexState *st, YYSTYPE *lval, const char *text, int len, int before_paren, int before_word)
{
    lval->tok.text = arena_strndup(text, (size_t)len);
    if (st->at_start) {
        Keyword k = kw_lookup(lval->tok.text);
        lval->tok.kw = k;
        if (before_paren && kw_call_form(k))
            return tok(st, NAME);
        if (kw_word_form(k))
            return tok(st, before_word ? KCODE : NAME);
        if (k == KW_ODE) return tok(st, KODE);
        if (k == KW_SAVE) return tok(st, KSAVE);
        if (k == KW_QUIT) return tok(st, KQUIT);
        if (k != KW_NONE) return tok(st, KEYWORD);
    }
    return tok(st, NAME);
}

static void newline(struct LexState *st)
{
    st->line++;
    st->col = 1;
}

/* the offset of the first byte that is not valid UTF-8, or -1 */
static long bad_utf8(const unsigned char *s, size_t n)
{
    for (size_t i = 0; i < n;) {
        unsigned c = s[i];
        size_t k;
        if (c == 0)
            return (long)i;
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
            return (long)i;
        for (size_t j = 1; j <= k; j++)
            if (i + j >= n || (s[i + j] & 0xC0) != 0x80)
                return (long)i;
        i += k + 1;
    }
    return -1;
}

static void check_utf8(const char *text, size_t n, Loc loc)
{
    long bad = bad_utf8((const unsigned char *)text, n);
    if (bad >= 0) {
        loc.off += (int)bad;
        loc.col += (int)bad;
        loc.end = loc.off + 1;
        diag_error(loc, "invalid character");
    }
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
                                check_utf8(yytext, yyleng, *yylloc);
                            }
"&"[ \t\r]*("%"[^\n]*)?\n   {
                                check_utf8(yytext, yyleng, *yylloc);
                                newline(yyextra);
                            }
"&"                         { diag_error(*yylloc, "'&' is only allowed at the end of a line"); return tok(yyextra, LEXERR); }
\n                          { int t = tok(yyextra, EOL); newline(yyextra); return t; }
";"                         { return tok(yyextra, yyextra->brackets > 0 ? ROWSEP : SEMI); }
":="                        { return tok(yyextra, ASSIGN2); }
[-+*/]"="                   { yylval->tok.num = yytext[0]; return tok(yyextra, CASSIGN); }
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
{ID}[ \t]+[^ \t\r\n(=:%&;,'\[+*/^-][^%\n]*  {
                                /* a name and words after it: a session command without
                                 * parentheses (11.2, the rows of base/command_list.h with
                                 * CMD_WORDS) at the start of a statement skips the rest of the
                                 * line up to a comment, so that a Windows path in
                                 * `SetWorkingDirectory C:\Homework3` is not read as tokens;
                                 * for any other name the words are read again */
                                int n = 0;
                                while (n < (int)yyleng && yytext[n] != ' ' && yytext[n] != '\t')
                                    n++;
                                yylloc->end = yylloc->off + n;
                                char *name = arena_strndup(yytext, (size_t)n);
                                if (!yyextra->at_start || !kw_skips_words(name)) {
                                    int drop = (int)yyleng - n;
                                    yyextra->off -= drop;
                                    yyextra->col -= drop;
                                    yyless(n);
                                }
                                return id_token(yyextra, yylval, yytext, n, 0, 1);
                            }
{ID}[ \t]*"("               {
                                /* a name before '(' (a call): the blanks and the '(' are read
                                 * again.  Matched whole and pushed back with yyless, not with
                                 * the trailing context {ID}/[ \t]*"(": a variable trailing
                                 * context makes flex keep a state per character in a buffer of
                                 * fixed size, which a token of more than 16 KB (a long comment)
                                 * overran */
                                int n = 0;
                                while (n < (int)yyleng && yytext[n] != ' ' && yytext[n] != '\t' && yytext[n] != '(')
                                    n++;
                                int drop = (int)yyleng - n;
                                yyextra->off -= drop;
                                yyextra->col -= drop;
                                yylloc->end = yylloc->off + n;
                                yyless(n);
                                return id_token(yyextra, yylval, yytext, n, 1, 0);
                            }
{ID}                        { return id_token(yyextra, yylval, yytext, (int)yyleng, 0, 0); }
"'"+                        { yylval->tok.num = (double)yyleng; return tok(yyextra, QUOTES); }
">"+                        { diag_error(*yylloc, "'>' must follow a name directly (vector suffix)"); return tok(yyextra, LEXERR); }
"."/({L}|[./])              { return tok(yyextra, DOT); }
"("                         {
                                if (++yyextra->parens > 10000) {
                                    if (yyextra->parens == 10001)
                                        diag_error(*yylloc, "expression too large");
                                    return tok(yyextra, LEXERR);
                                }
                                return tok(yyextra, '(');
                            }
")"                         { if (yyextra->parens > 0) yyextra->parens--; return tok(yyextra, ')'); }
[-+*/^\[\]{},=:]            { return tok(yyextra, yytext[0]); }
.                           {
                                unsigned char c = (unsigned char)yytext[0];
                                if (c >= 0x80 || c < 0x20)
                                    diag_error(*yylloc, "invalid character");
                                else
                                    diag_error(*yylloc, "invalid character '%c'", c);
                                return tok(yyextra, LEXERR);
                            }
%%
