/* parser/grammar.y - the statement and expression grammar of language.md.
 *
 * General on purpose: every statement form of the language parses here, and
 * eval/ gives it meaning (or the "not supported by this version" error).  A
 * call's arguments may be any expression, `name = value`, a value with a unit,
 * a range `n1:n2` or `:` alone, and bare words: the command table decides what
 * a command takes (language.md, "Diagnostics": the name of a call comes first).
 * Actions only call ast_* constructors. */
%code top {
#include <ctype.h>
#include <stdio.h>
#include <string.h>
}
%code requires {
#include "ast.h"
#include "parse_state.h"
}
%code provides {
int mg_yylex(MG_YYSTYPE *yylval, Loc *yylloc, void *scanner);
}
%code {
static void mg_yyerror(Loc *loc, void *scanner, ParseCtx *ctx, const char *msg);
}
%code {
#define YYMAXDEPTH 100000
#define YYINITDEPTH 1000
#define YYLLOC_DEFAULT(Cur, Rhs, N)                                     \
    do {                                                                \
        if (N) {                                                        \
            (Cur) = YYRHSLOC(Rhs, 1);                                   \
            (Cur).end = YYRHSLOC(Rhs, N).end;                           \
        } else {                                                        \
            (Cur) = YYRHSLOC(Rhs, 0);                                   \
            (Cur).off = (Cur).end;                                      \
        }                                                               \
    } while (0)

static Stmt *stmt_new(StmtKind kind, Loc loc)
{
    Stmt *s = arena_alloc(sizeof *s);
    s->kind = kind;
    s->loc = loc;
    s->line = loc.line;
    return s;
}

static void add_stmt(ParseCtx *ctx, Stmt *s, int silent)
{
    Program *p = ctx->prog;
    s->silent = silent;
    Stmt **v = arena_alloc((size_t)(p->nstmts + 1) * sizeof *v);
    if (p->nstmts)
        memcpy(v, p->stmts, (size_t)p->nstmts * sizeof *v);
    v[p->nstmts++] = s;
    p->stmts = v;
}

static AstUnit *unit_name(ParseCtx *ctx, Loc loc, const char *text)
{
    Program *p = ctx->prog;
    AstUnit *u = ast_unit(UN_NAME, loc, NULL, NULL);
    u->name = text;
    if (p->nunits == p->capunits) {
        p->capunits = p->capunits ? 2 * p->capunits : 16;
        const AstUnit **v = arena_alloc((size_t)p->capunits * sizeof *v);
        if (p->nunits)
            memcpy(v, p->units, (size_t)p->nunits * sizeof *v);
        p->units = v;
    }
    p->units[p->nunits++] = u;
    return u;
}

static void add_item(Stmt *s, AstItem *it, int comma)
{
    AstItem **v = arena_alloc((size_t)(s->nitems + 1) * sizeof *v);
    if (s->nitems)
        memcpy(v, s->items, (size_t)s->nitems * sizeof *v);
    it->comma_before = comma;
    v[s->nitems++] = it;
    s->items = v;
}

static AstItem *item_new(Loc loc, Ast *target, Ast *value, Loc eq, AstUnit *unit)
{
    AstItem *it = arena_alloc(sizeof *it);
    it->loc = loc;
    it->target = target;
    it->value = value;
    it->eq_loc = eq;
    it->unit = unit;
    return it;
}

/* A unit exponent or denominator as an int: an integer of magnitude at most UEXP_MAX, as the
 * units parser allows; anything else (2.5, 1E300) is UEXP_BAD, which eval reports as a
 * malformed exponent. (A plain (int) cast of a double out of range is undefined.) */
enum { UEXP_MAX = 1000, UEXP_BAD = 1 << 20 };
static int uexp_int(double v)
{
    return v >= -UEXP_MAX && v <= UEXP_MAX && v == (double)(int)v ? (int)v : UEXP_BAD;
}

static Ast *name_node(Loc loc, const char *text, int suffix)
{
    Ast *a = ast_new(AST_NAME, loc);
    a->text = text;
    a->suffix = suffix;
    return a;
}
}

%define api.pure full
%define api.prefix {mg_yy}
%define api.location.type {Loc}
%define parse.error custom
%locations
%expect 0
%lex-param {void *scanner}
%parse-param {void *scanner} {ParseCtx *ctx}

%union {
    TokVal tok;
    Ast *ast;
    AstItem *item;
    AstUnit *unit;
    Stmt *stmt;
    int num;
}

%token <tok> NUM "number" NAME "name" VNAME "vector name" DNAME "dyadic name"
%token <tok> KEYWORD "keyword" KODE "ODE" KSAVE "Save" KQUIT "Quit" KCODE "Code" QUOTES "'"
%token <tok> CASSIGN "compound assignment"
%token ZEROVEC "0>" ZERODYAD "0>>" UNITDYAD "1>>"
%token EOL "end of line" SEMI ";" ROWSEP "; (row separator)" ASSIGN2 ":=" DOT "." LEXERR "invalid token"

%type <stmt> stmt items items_n items_u
%type <item> item_n item_u
%type <ast> expr postfix primary args_opt args arg rows row ranges
%type <unit> unit uterm uterm1 uatom uatom1
%type <num> uexp sign

%left '+' '-'
%left '*' '/'
%precedence UMINUS
%right '^'

%%

file
    : %empty
    | file line
    ;

line
    : stmt EOL              { add_stmt(ctx, $1, 0); }
    | stmt SEMI             { add_stmt(ctx, $1, 1); }
    | KQUIT EOL             { Stmt *s = stmt_new(ST_QUIT, @1); add_stmt(ctx, s, 0); ctx->prog->quit_line = @1.line; YYACCEPT; }
    | KQUIT SEMI            { Stmt *s = stmt_new(ST_QUIT, @1); add_stmt(ctx, s, 1); ctx->prog->quit_line = @1.line; YYACCEPT; }
    | EOL
    | SEMI
    | error EOL             { yyerrok; }
    | error SEMI            { yyerrok; }
    ;

stmt
    : KEYWORD               { $$ = stmt_new(ST_KEYWORD, @1); $$->kw = $1.kw; $$->kw_loc = @1; }
    | items                 { $$ = $1; }
    | KODE '(' args_opt ')'
                            { $$ = stmt_new(ST_ODE, @$); $$->kw = KW_ODE; $$->kw_loc = @1;
                              if ($3) { $$->args = $3->args; $$->nargs = $3->nargs; } }
    | KODE '(' args_opt ')' stem
                            { $$ = stmt_new(ST_ODE, @$); $$->kw = KW_ODE; $$->kw_loc = @1;
                              if ($3) { $$->args = $3->args; $$->nargs = $3->nargs; }
                              $$->stem_loc = @5; $$->stem = arena_strndup(diag_source() + @5.off, (size_t)(@5.end - @5.off)); }
    | KCODE KODE '(' args_opt ')'
                            { $$ = stmt_new(ST_ODE, @$); $$->kw = KW_ODE; $$->kw_loc = @2;     /* Code ODE() (11.2) */
                              if ($4) { $$->args = $4->args; $$->nargs = $4->nargs; } }
    | KCODE KODE '(' args_opt ')' stem
                            { $$ = stmt_new(ST_ODE, @$); $$->kw = KW_ODE; $$->kw_loc = @2;
                              if ($4) { $$->args = $4->args; $$->nargs = $4->nargs; }
                              $$->stem_loc = @6; $$->stem = arena_strndup(diag_source() + @6.off, (size_t)(@6.end - @6.off)); }
    | KCODE NAME '(' args_opt ')'
                            { $$ = stmt_new(ST_KEYWORD, @$); $$->kw = KW_CODE; $$->kw_loc = @1;   /* Code Algebraic() */
                              $$->rhs = $4 ? $4 : ast_new(AST_CALL, loc_span(@2, @5)); $$->rhs->loc = loc_span(@2, @5);
                              $$->rhs->text = $2.text; $$->rhs->name_loc = @2; }
    | KCODE NAME '(' args_opt ')' stem
                            { $$ = stmt_new(ST_KEYWORD, @$); $$->kw = KW_CODE; $$->kw_loc = @1;
                              $$->rhs = $4 ? $4 : ast_new(AST_CALL, loc_span(@2, @5)); $$->rhs->loc = loc_span(@2, @5);
                              $$->rhs->text = $2.text; $$->rhs->name_loc = @2;
                              $$->stem_loc = @6; $$->stem = arena_strndup(diag_source() + @6.off, (size_t)(@6.end - @6.off)); }
    | KSAVE stem            { $$ = stmt_new(ST_SAVE, @$); $$->kw = KW_SAVE; $$->kw_loc = @1;
                              $$->stem_loc = @2; $$->stem = arena_strndup(diag_source() + @2.off, (size_t)(@2.end - @2.off)); }
    | KSAVE                 { $$ = stmt_new(ST_SAVE, @$); $$->kw = KW_SAVE; $$->kw_loc = @1; }
    | expr                  { $$ = stmt_new(ST_EXPR, @$); $$->rhs = $1; }
    | expr '=' expr         { $$ = stmt_new(ST_ASSIGN, @$); $$->lhs = $1; $$->rhs = $3; $$->op = '='; $$->op_loc = @2; }
    | expr ASSIGN2 expr     { $$ = stmt_new(ST_ASSIGN, @$); $$->lhs = $1; $$->rhs = $3; $$->op = ':'; $$->op_loc = @2; }
    | expr CASSIGN expr     { $$ = stmt_new(ST_ASSIGN, @$); $$->lhs = $1; $$->rhs = $3; $$->op = (int)$2.num; $$->op_loc = @2; }
    | items ','             { $$ = $1; }            /* `Constant mA, mB,`: the comma is ignored (1.3) */
    ;

/* The items of a keyword statement.  After an item with a unit a comma may be
 * missing (Output lists, language.md 10.2); eval warns about it. */
items
    : items_n
    | items_u
    ;

items_n
    : KEYWORD item_n        { $$ = stmt_new(ST_KEYWORD, @$); $$->kw = $1.kw; $$->kw_loc = @1; add_item($$, $2, 1); }
    | items ',' item_n      { $$ = $1; $$->loc.end = @3.end; add_item($$, $3, 1); }
    | items_u item_n        { $$ = $1; $$->loc.end = @2.end; add_item($$, $2, 0); }
    ;

items_u
    : KEYWORD item_u        { $$ = stmt_new(ST_KEYWORD, @$); $$->kw = $1.kw; $$->kw_loc = @1; add_item($$, $2, 1); }
    | items ',' item_u      { $$ = $1; $$->loc.end = @3.end; add_item($$, $3, 1); }
    | items_u item_u        { $$ = $1; $$->loc.end = @2.end; add_item($$, $2, 0); }
    ;

/* `b+`, `k- = 3`: a sign-restricted constant (1.3); `x := 3`: as `x = 3` (10.1) */
item_n
    : expr                  { $$ = item_new(@$, $1, NULL, loc_none, NULL); }
    | expr '=' expr         { $$ = item_new(@$, $1, $3, @2, NULL); }
    | expr ASSIGN2 expr     { $$ = item_new(@$, $1, $3, @2, NULL); }
    | expr sign             { $$ = item_new(@$, $1, NULL, loc_none, NULL); $$->sign = $2; $$->sign_loc = @2; }
    | expr sign '=' expr    { $$ = item_new(@$, $1, $4, @3, NULL); $$->sign = $2; $$->sign_loc = @2; }
    ;

item_u
    : expr unit             { $$ = item_new(@$, $1, NULL, loc_none, $2); }
    | expr '=' expr unit    { $$ = item_new(@$, $1, $3, @2, $4); }
    | expr ASSIGN2 expr unit
                            { $$ = item_new(@$, $1, $3, @2, $4); }
    | expr sign '=' expr unit
                            { $$ = item_new(@$, $1, $4, @3, $5); $$->sign = $2; $$->sign_loc = @2; }
    ;

sign
    : '+'                   { $$ = '+'; }
    | '-'                   { $$ = '-'; }
    ;

unit
    : uterm1
    | unit '*' uterm        { $$ = ast_unit(UN_MUL, @$, $1, $3); }
    | unit '/' uterm        { $$ = ast_unit(UN_DIV, @$, $1, $3); }
    ;

uterm1
    : uatom1
    | uatom1 '^' uexp       { $$ = ast_unit(UN_POW, @$, $1, NULL); $$->num = $3; $$->den = 1; }
    | uatom1 '^' '(' uexp '/' NUM ')'
                            { $$ = ast_unit(UN_POW, @$, $1, NULL); $$->num = $4; $$->den = uexp_int($6.num); }
    ;

uterm
    : uatom
    | uatom '^' uexp        { $$ = ast_unit(UN_POW, @$, $1, NULL); $$->num = $3; $$->den = 1; }
    | uatom '^' '(' uexp '/' NUM ')'
                            { $$ = ast_unit(UN_POW, @$, $1, NULL); $$->num = $4; $$->den = uexp_int($6.num); }
    ;

uatom1
    : NAME                  { $$ = unit_name(ctx, @1, $1.text); }
    | NUM                   { $$ = ast_unit(UN_ONE, @1, NULL, NULL); $$->name = $1.text; }
    ;

uatom
    : uatom1
    | '(' unit ')'          { $$ = $2; }
    ;

uexp
    : NUM                   { $$ = uexp_int($1.num); }
    | '-' NUM               { $$ = -uexp_int($2.num); }
    | '(' NUM ')'           { $$ = uexp_int($2.num); }
    | '(' '-' NUM ')'       { $$ = -uexp_int($3.num); }
    ;

stem
    : stem_tok
    | stem stem_tok
    ;

stem_tok: NAME | NUM | DOT | '-' | '/' ;

expr
    : expr '+' expr         { $$ = ast_bin('+', $1, $3); }
    | expr '-' expr         { $$ = ast_bin('-', $1, $3); }
    | expr '*' expr         { $$ = ast_bin('*', $1, $3); }
    | expr '/' expr         { $$ = ast_bin('/', $1, $3); }
    | expr '^' expr         { $$ = ast_bin('^', $1, $3); }
    | '-' expr %prec UMINUS { $$ = ast_un(AST_NEG, @$, $2); }
    | '+' expr %prec UMINUS { $$ = ast_un(AST_POS, @$, $2); }
    | postfix
    ;

postfix
    : primary
    | NAME '(' args_opt ')' { $$ = $3 ? $3 : ast_new(AST_CALL, @$); $$->kind = AST_CALL; $$->loc = @$;
                              $$->text = $1.text; $$->name_loc = @1; }
    | postfix DOT NAME '(' args_opt ')'
                            { $$ = $5 ? $5 : ast_new(AST_METHOD, @$); $$->kind = AST_METHOD; $$->loc = @$;
                              $$->text = $3.text; $$->name_loc = @3; $$->a = $1; }
    | postfix '[' args ']'  { $$ = $3; $$->kind = AST_INDEX; $$->loc = @$; $$->a = $1; }
    | postfix QUOTES        { $$ = ast_un(AST_MARK, @$, $1); $$->marks = (int)$2.num; }
    ;

primary
    : NUM                   { $$ = ast_new(AST_NUM, @1); $$->text = $1.text; $$->num = $1.num; }
    | NAME                  { $$ = name_node(@1, $1.text, 0); }
    | VNAME                 { $$ = name_node(@1, $1.text, 1); }
    | DNAME                 { $$ = name_node(@1, $1.text, 2); }
    | ZEROVEC               { $$ = ast_new(AST_ZEROVEC, @1); }
    | ZERODYAD              { $$ = ast_new(AST_ZERODYAD, @1); }
    | UNITDYAD              { $$ = ast_new(AST_UNITDYAD, @1); }
    | '(' expr ')'          { $$ = $2; $$->loc = @$; }
    | '[' rows ']'          { $$ = $2; $$->loc = @$; }
    | NAME '{' ranges '}'   { $$ = $3; $$->kind = AST_RANGE; $$->loc = @$; $$->a = name_node(@1, $1.text, 0); }
    ;

ranges
    : NUM                   { $$ = ast_new(AST_RANGE, @$); Ast *one = ast_new(AST_NUM, @1); one->text = "1"; one->num = 1;
                              ast_add_arg($$, one); Ast *n = ast_new(AST_NUM, @1); n->text = $1.text; n->num = $1.num; ast_add_arg($$, n); }
    | NUM ':' NUM           { $$ = ast_new(AST_RANGE, @$); Ast *a = ast_new(AST_NUM, @1); a->text = $1.text; a->num = $1.num;
                              Ast *b = ast_new(AST_NUM, @3); b->text = $3.text; b->num = $3.num; ast_add_arg($$, a); ast_add_arg($$, b); }
    | ranges ',' NUM ':' NUM
                            { $$ = $1; Ast *a = ast_new(AST_NUM, @3); a->text = $3.text; a->num = $3.num;
                              Ast *b = ast_new(AST_NUM, @5); b->text = $5.text; b->num = $5.num; ast_add_arg($$, a); ast_add_arg($$, b); }
    ;

rows
    : row                   { $$ = ast_new(AST_MATRIX, @$); ast_add_arg($$, $1); }
    | rows ROWSEP row       { $$ = $1; ast_add_arg($$, $3); }
    ;

row
    : expr                  { $$ = ast_new(AST_ROW, @$); ast_add_arg($$, $1); }
    | row ',' expr          { $$ = $1; $$->loc.end = @3.end; ast_add_arg($$, $3); }
    ;

args_opt
    : %empty                { $$ = NULL; }
    | args
    ;

args
    : arg                   { $$ = ast_new(AST_CALL, @$); ast_add_arg($$, $1); }
    | args ',' arg          { $$ = $1; ast_add_arg($$, $3); }
    ;

arg
    : expr
    | expr unit             { $$ = ast_un(AST_UNIT, @$, $1); $$->unit = $2; }
    | expr '=' expr         { $$ = ast_bin('=', $1, $3); $$->kind = AST_EQ; $$->op = '='; $$->name_loc = @2; }
    | expr '=' expr unit    { Ast *v = ast_un(AST_UNIT, loc_span(@3, @4), $3); v->unit = $4;
                              $$ = ast_bin('=', $1, v); $$->kind = AST_EQ; $$->op = '='; $$->name_loc = @2; }
    | expr ASSIGN2 expr     { $$ = ast_bin(':', $1, $3); $$->kind = AST_EQ; $$->op = ':'; $$->name_loc = @2; }
    | expr ':' expr         { $$ = ast_bin(':', $1, $3); $$->kind = AST_SPAN; $$->name_loc = @2; }
    | ':'                   { $$ = ast_new(AST_SPAN, @1); $$->name_loc = @1; }
    ;

%%

static void mg_yyerror(Loc *loc, void *scanner, ParseCtx *ctx, const char *msg)
{
    (void)scanner;
    (void)ctx;
    diag_error(*loc, "%s", strcmp(msg, "memory exhausted") == 0 ? "expression too large" : msg);
}

/* Is a token with this printed name among the expected ones? */
static int expects(const yysymbol_kind_t *v, int n, const char *name)
{
    for (int i = 0; i < n; i++)
        if (strcmp(yysymbol_name(v[i]), name) == 0)
            return 1;
    return 0;
}

/* A statement that starts with two names (`Inptu phi = 30 deg`, `RigidFrme R`) is a
 * misspelt or unknown statement keyword (language.md, "Diagnostics"): one error at the
 * first name, with the did-you-mean hint. loc is the second name. */
static void failed_name(Program *prog, const char *src, int b, int e, int line, int col)
{
    const char **n = arena_alloc((size_t)(prog->nfailed + 1) * sizeof *n);
    Loc *l = arena_alloc((size_t)(prog->nfailed + 1) * sizeof *l);
    if (prog->nfailed) {
        memcpy(n, prog->failed_names, (size_t)prog->nfailed * sizeof *n);
        memcpy(l, prog->failed_locs, (size_t)prog->nfailed * sizeof *l);
    }
    n[prog->nfailed] = arena_strndup(src + b, (size_t)(e - b));
    l[prog->nfailed] = (Loc){line, col, b, e};
    prog->failed_names = n;
    prog->failed_locs = l;
    prog->nfailed++;
}

/* the names of the items of an unknown statement: the first name after the keyword and each
 * name after a comma outside parentheses, up to the end of the line or a comment */
static void unknown_statement_names(Program *prog, const char *src, Loc second)
{
    int depth = 0, want = 1, col = second.col;
    for (int p = second.off; src[p] && src[p] != '\n' && src[p] != '\r' && src[p] != '%'; p++, col++) {
        char c = src[p];
        if (c == '(' || c == '[' || c == '{')
            depth++;
        else if ((c == ')' || c == ']' || c == '}') && depth > 0)
            depth--;
        else if (c == ',' && depth == 0)
            want = 1;
        else if (want && (isalpha((unsigned char)c) || c == '_')) {
            int e = p;
            while (isalnum((unsigned char)src[e]) || src[e] == '_')
                e++;
            failed_name(prog, src, p, e, second.line, col);
            col += e - p - 1;
            p = e - 1;
            want = 0;
        } else if (c != ' ' && c != '\t')
            want = 0;
    }
}

static int unknown_statement(const char *src, Loc loc)
{
    int p = loc.off;
    while (p > 0 && (src[p - 1] == ' ' || src[p - 1] == '\t'))
        p--;
    if (p == loc.off)
        return 0;
    int e = p;
    while (p > 0 && (isalnum((unsigned char)src[p - 1]) || src[p - 1] == '_'))
        p--;
    if (p == e || !isalpha((unsigned char)src[p]))
        return 0;
    int b = p;
    while (b > 0 && (src[b - 1] == ' ' || src[b - 1] == '\t'))
        b--;
    if (b > 0 && src[b - 1] != '\n' && src[b - 1] != '\r' && src[b - 1] != ';')
        return 0;
    char *word = arena_strndup(src + p, (size_t)(e - p));
    const char *kws[KW_COUNT];
    for (int k = 1; k < KW_COUNT; k++)
        kws[k - 1] = kw_name((Keyword)k);
    Loc at = {loc.line, loc.col - (loc.off - p), p, e};
    /* `FRAMES A, B` in a file read as MotionGenesis (language.md 12) */
    const char *hint = autolev_form(word, AL_WORD) ? " (an Autolev 4.1 statement)" : diag_hint(word, kws, KW_COUNT - 1);
    diag_error(at, "unknown statement '%s'%s", word, hint);
    return 1;
}

static int yyreport_syntax_error(const yypcontext_t *yyctx, void *scanner, ParseCtx *ctx)
{
    (void)scanner;
    (void)ctx;
    yysymbol_kind_t tok = yypcontext_token(yyctx);
    Loc loc = *yypcontext_location(yyctx);
    if (tok == YYSYMBOL_LEXERR)
        return 0;                               /* already reported by the scanner */
    yysymbol_kind_t exp[64];
    int n = yypcontext_expected_tokens(yyctx, exp, 64);
    if (n < 0)
        n = 0;
    const char *src = diag_source();
    int len = loc.end - loc.off;
    if (len > 40)
        len = 40;
    if (tok == YYSYMBOL_EOL || tok == YYSYMBOL_SEMI || tok == YYSYMBOL_YYEOF) {
        if (expects(exp, n, "')'"))
            diag_error(loc, "missing ')'");
        else if (expects(exp, n, "']'"))
            diag_error(loc, "missing ']'");
        else if (expects(exp, n, "'}'"))
            diag_error(loc, "missing '}'");
        else
            diag_error(loc, "the statement ends too early; an expression is expected");
        return 0;
    }
    if ((tok == YYSYMBOL_NAME || tok == YYSYMBOL_NUM || tok == YYSYMBOL_VNAME || tok == YYSYMBOL_DNAME)
        && (expects(exp, n, "'+'") || expects(exp, n, "end of line"))) {
        if (tok == YYSYMBOL_NAME && unknown_statement(src, loc)) {
            unknown_statement_names(ctx->prog, src, loc);
            return 0;
        }
        diag_error(loc, "expected an operator before '%.*s'", len, src + loc.off);
        return 0;
    }
    if (expects(exp, n, "end of line")) {
        diag_error(loc, "unexpected '%.*s' after the end of the statement", len, src + loc.off);
        return 0;
    }
    diag_error(loc, "unexpected '%.*s'", len, src + loc.off);
    return 0;
}
