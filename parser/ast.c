/* parser/ast.c - syntax tree constructors and the driver of the parser. */
#include "ast.h"

#include <string.h>

#include "parse_state.h"
#include "grammar.h"
#include "lexer.h"

static const char *const kw_names[] = {
    "",
#define KEYWORD(id, name, args, fn, flags) name,
#include "command_list.h"
};

static const unsigned kw_flags[] = {
    0,
#define KEYWORD(id, name, args, fn, flags) flags,
#include "command_list.h"
};

const char *kw_name(Keyword k) { return kw_names[k]; }

Keyword kw_lookup(const char *text)
{
    for (int k = 1; k < KW_COUNT; k++)
        if (name_eq(text, kw_names[k]))
            return (Keyword)k;
    return KW_NONE;
}

int kw_call_form(Keyword k) { return (kw_flags[k] & CMD_KW_CALL) != 0; }
int kw_word_form(Keyword k) { return (kw_flags[k] & CMD_KW_WORD) != 0; }

/* the rows whose words after the name are skipped (CMD_WORDS) */
typedef struct WordsRow { const char *name; unsigned flags; } WordsRow;
static const WordsRow words_rows[] = {
#define STATEMENT(name, lo, hi, args, tag, fn, variant, flags, usage) {name, flags},
#define SETTING(name) {name, CMD_WORDS},
#include "command_list.h"
};

int kw_skips_words(const char *name)
{
    for (size_t i = 0; i < sizeof words_rows / sizeof words_rows[0]; i++)
        if ((words_rows[i].flags & CMD_WORDS) && name_eq(name, words_rows[i].name))
            return 1;
    return 0;
}

Loc loc_span(Loc a, Loc b)
{
    a.end = b.end;
    return a;
}

Ast *ast_new(AstKind kind, Loc loc)
{
    Ast *a = arena_alloc(sizeof *a);
    a->kind = kind;
    a->loc = loc;
    return a;
}

Ast *ast_bin(int op, Ast *a, Ast *b)
{
    Ast *n = ast_new(AST_BIN, loc_span(a->loc, b->loc));
    n->op = op;
    n->a = a;
    n->b = b;
    return n;
}

Ast *ast_un(AstKind kind, Loc loc, Ast *a)
{
    Ast *n = ast_new(kind, loc);
    n->a = a;
    return n;
}

void ast_add_arg(Ast *call, Ast *arg)
{
    Ast **v = arena_alloc((size_t)(call->nargs + 1) * sizeof *v);
    if (call->nargs)
        memcpy(v, call->args, (size_t)call->nargs * sizeof *v);
    v[call->nargs++] = arg;
    call->args = v;
}

AstUnit *ast_unit(UnitKind kind, Loc loc, AstUnit *a, AstUnit *b)
{
    AstUnit *u = arena_alloc(sizeof *u);
    u->kind = kind;
    u->loc = loc;
    u->a = a;
    u->b = b;
    return u;
}

char *ast_source_text(Loc loc)
{
    const char *src = diag_source();
    int n = loc.end - loc.off;
    char *out = arena_alloc((size_t)(n > 0 ? n : 0) + 1);
    int k = 0;
    for (int i = loc.off; i < loc.end; i++) {
        char c = src[i];
        if (c == '&') {                         /* a continuation: skip to the next line */
            while (i < loc.end && src[i] != '\n')
                i++;
            continue;
        }
        if (c != ' ' && c != '\t' && c != '\r' && c != '\n')
            out[k++] = c;
    }
    out[k] = 0;
    return out;
}

char *ast_source_raw(Loc loc)
{
    const char *src = diag_source();
    int n = loc.end - loc.off;
    char *out = arena_alloc((size_t)(n > 0 ? n : 0) + 1);
    int k = 0;
    for (int i = loc.off; i < loc.end; i++) {
        char c = src[i];
        if (c == '&') {                         /* a continuation: one blank for the line break */
            while (i < loc.end && src[i] != '\n')
                i++;
            while (i + 1 < loc.end && (src[i + 1] == ' ' || src[i + 1] == '\t'))
                i++;
            c = ' ';
        }
        if (c == '\r' || c == '\n')
            c = ' ';
        out[k++] = c;
    }
    out[k] = 0;
    return out;
}

int mg_yyparse(void *scanner, ParseCtx *ctx);

Program *parse_file(const char *filename, const char *text, size_t len)
{
    (void)filename;
    ParseCtx ctx = {0};
    ctx.prog = arena_alloc(sizeof *ctx.prog);
    struct LexState st = {1, 1, 0, 1, 0, 0};
    yyscan_t scanner;
    mg_yylex_init_extra(&st, &scanner);
    YY_BUFFER_STATE buf = mg_yy_scan_bytes(text, (int)len, scanner);
    diag_hold(1);               /* eval prints them in the order of the statements (diag.h) */
    mg_yyparse(scanner, &ctx);
    diag_hold(0);
    mg_yy_delete_buffer(buf, scanner);
    mg_yylex_destroy(scanner);
    return ctx.prog;
}
