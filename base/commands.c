/* base/commands.c - the rows of the command table (base/command_list.h) as data, without their
 * handlers (eval/cmd_table.c binds them): the look-ups every stage may use, and the listing of
 * `mgc --commands`. */
#include "commands.h"

#include "base.h"

const Cmd cmd_rows[] = {
#define KEYWORD(i, n, a, f, fl) {.name = n, .kind = CK_KEYWORD, .lo = -1, .args = a, .variant = KW_##i, .flags = fl},
#define STATEMENT(n, l, h, a, t, f, v, fl, u) \
    {.name = n, .kind = CK_STATEMENT, .tag = TAG_##t, .lo = l, .hi = h, .args = a, .usage = u, .variant = v, .flags = fl},
#define METHOD(n, r, l, h, a, t, f, v, fl, u, wt, wy) \
    {.name = n, .kind = CK_METHOD, .tag = TAG_##t, .recv = r, .lo = l, .hi = h, .args = a, .usage = u, .variant = v, .flags = fl, \
     .what = wt, .why = wy},
#define FUNCTION(n, l, h, a, t, f, v, fl, u) \
    {.name = n, .kind = CK_FUNCTION, .tag = TAG_##t, .lo = l, .hi = h, .args = a, .usage = u, .variant = v, .flags = fl},
#define SCALAR(n, l, h, a, t, f, v, fl) {.name = n, .kind = CK_SCALAR, .tag = TAG_##t, .lo = l, .hi = h, .args = a, .variant = v, .flags = fl},
#define MATH(i, n, ar, a, cn, mn, pn) \
    {.name = n, .kind = CK_MATH, .lo = (ar) < 0 ? 2 : (ar), .hi = (ar) < 0 ? CMD_MANY : (ar), .args = a, .variant = FN_##i},
#define MATH_AS(n, ar, a, f, v) {.name = n, .kind = CK_MATH, .lo = ar, .hi = ar, .args = a, .variant = v},
#define SETTING(n) {.name = n, .kind = CK_SETTING, .tag = TAG_IGNORED, .lo = 0, .hi = CMD_MANY, .args = "any...", .flags = CMD_WORDS},
#define PREDEFINED(i, n, fl) {.name = n, .kind = CK_NAME, .lo = -1, .variant = PRE_##i, .flags = fl},
#include "command_list.h"
    {.name = NULL}};

const AutolevRow autolev_rows[] = {
#define AUTOLEV(n, f) {n, f},
#include "command_list.h"
    {NULL, 0}};

int autolev_form(const char *name, int form)
{
    for (const AutolevRow *r = autolev_rows; r->name; r++)
        if ((r->form & form) && name_eq(r->name, name))
            return r->form;
    return 0;
}

const Cmd *cmd_find(const char *name, CmdKind kind)
{
    for (const Cmd *c = cmd_rows; c->name; c++)
        if (c->kind == kind && c->tag == TAG_CORE && name_eq(c->name, name))
            return c;
    return NULL;
}

const Cmd *cmd_named(const char *name)
{
    for (const Cmd *c = cmd_rows; c->name; c++)
        if (name_eq(c->name, name))
            return c;
    return NULL;
}

const Cmd *cmd_keyword(Keyword kw)
{
    for (const Cmd *c = cmd_rows; c->name; c++)
        if (c->kind == CK_KEYWORD && c->variant == (int)kw)
            return c;
    return NULL;
}

const Cmd *cmd_tagged(const char *name, CmdTag tag)
{
    for (const Cmd *c = cmd_rows; c->name; c++)
        if (c->tag == tag && name_eq(c->name, name))
            return c;
    return NULL;
}

const char *cmd_receivers_text(unsigned recv)
{
    static const struct { unsigned bit; const char *text; } names[] = {
#define R(bit, word, text) {bit, text},
        CMD_RECEIVERS(R)
#undef R
    };
    const char *out = "";
    int n = 0, k = 0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        n += (recv & names[i].bit) != 0;
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (recv & names[i].bit) {
            k++;
            out = arena_printf("%s%s%s", out, k == 1 ? "" : k == n ? " or " : ", ", names[i].text);
        }
    return out;
}

/* ---- mgc --commands ---- */

static const char *const kind_words[] = {
    [CK_KEYWORD] = "keyword", [CK_STATEMENT] = "statement", [CK_METHOD] = "method", [CK_FUNCTION] = "function",
    [CK_SCALAR] = "function", [CK_MATH] = "math", [CK_SETTING] = "setting", [CK_NAME] = "name"};
static const char *const tag_words[] = {[TAG_CORE] = "CORE", [TAG_LATER] = "LATER", [TAG_IGNORED] = "ignored"};

/* the receivers as words: "frame,body" */
static const char *receiver_words(unsigned recv)
{
    static const struct { unsigned bit; const char *word; } words[] = {
#define R(bit, word, text) {bit, word},
        CMD_RECEIVERS(R)
#undef R
    };
    const char *out = "";
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
        if (recv & words[i].bit)
            out = arena_printf("%s%s%s", out, *out ? "," : "", words[i].word);
    return *out ? out : "-";
}

/* mgc --commands: one line per name and kind, in the order of the table, seven fields
 * separated by tabs (docs/commands.md):
 *   NAME  KIND  TAG  RECEIVERS  COUNT  ARGS  USAGE
 * KIND keyword, statement, method, function, math, setting or name (a FUNCTION and the SCALAR of
 * its name are one function, with the lowest count of the two); TAG CORE, LATER or ignored;
 * RECEIVERS the receivers of a method (frame, body, point, particle, system) or "-"; COUNT
 * "lo..hi", "lo..n" (any number from lo), "any", or "-" for a name; ARGS the kinds of the arguments, "-" for
 * none; USAGE what `NAME expects`, or "-".  Read by tests/e2e/commands.sh, name_lists.sh and
 * the script generator. */
void cmd_print_table(FILE *out)
{
    for (const Cmd *c = cmd_rows; c->name; c++) {
        const char *kind = kind_words[c->kind];
        int dup = 0, lo = c->lo, hi = c->hi;
        for (const Cmd *d = cmd_rows; d < c && !dup; d++)
            dup = name_eq(d->name, c->name) && kind_words[d->kind] == kind;
        if (dup)
            continue;
        for (const Cmd *d = c + 1; d->name; d++)
            if (name_eq(d->name, c->name) && kind_words[d->kind] == kind && d->lo >= 0 && (lo < 0 || d->lo < lo))
                lo = d->lo;
        fprintf(out, "%s\t%s\t%s\t%s\t", c->name, kind, tag_words[c->tag], c->kind == CK_METHOD ? receiver_words(c->recv) : "-");
        if (c->kind == CK_NAME)
            fprintf(out, "-");
        else if (lo < 0)
            fprintf(out, "any");
        else if (hi == CMD_MANY)
            fprintf(out, "%d..n", lo);
        else
            fprintf(out, "%d..%d", lo, hi);
        fprintf(out, "\t%s\t%s\n", c->args && *c->args ? c->args : "-", c->usage ? c->usage : "-");
    }
}
