/* eval/transcript.c - the echo transcript of language.md 11.1: source lines
 * numbered (n), responses `-> (n) name = value`, an empty line after a line
 * with responses. */
#include "transcript.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void tr_put(Eval *ev, const char *s)
{
    size_t k = strlen(s);
    if (ev->trn + k + 1 > ev->trcap) {
        ev->trcap = (ev->trn + k + 1) * 2;
        ev->tr = xrealloc(ev->tr, ev->trcap);
    }
    memcpy(ev->tr + ev->trn, s, k + 1);
    ev->trn += k;
}

/* [start, stop) of physical line `line` (1-based) in the source */
static int line_span(int line, size_t *start, size_t *stop)
{
    const char *src = diag_source();
    size_t len = strlen(src), i = 0;
    for (int l = 1; l < line; l++) {
        const char *nl = memchr(src + i, '\n', len - i);
        if (!nl)
            return 0;
        i = (size_t)(nl - src) + 1;
    }
    if (i >= len)
        return 0;
    size_t j = i;
    while (j < len && src[j] != '\n')
        j++;
    *start = i;
    *stop = j > i && src[j - 1] == '\r' ? j - 1 : j;
    return 1;
}

static int blank(const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (s[i] != ' ' && s[i] != '\t' && s[i] != '\r')
            return 0;
    return 1;
}

/* Does [s, s+n) end with a continuation '&' (before any comment)?  Sets
 * *amp to its offset and *comment to the comment's offset (or n). */
static int continued(const char *s, size_t n, size_t *amp, size_t *comment)
{
    size_t c = n;
    for (size_t i = 0; i < n; i++)
        if (s[i] == '%') {
            c = i;
            break;
        }
    size_t j = c;
    while (j > 0 && (s[j - 1] == ' ' || s[j - 1] == '\t'))
        j--;
    *comment = c;
    if (j > 0 && s[j - 1] == '&') {
        *amp = j - 1;
        return 1;
    }
    return 0;
}

void tr_echo_through(Eval *ev, int line)
{
    const char *src = diag_source();
    while (ev->echoed_line < line) {
        size_t a, b;
        if (!line_span(ev->echoed_line + 1, &a, &b)) {
            ev->echoed_line = line;
            break;
        }
        ev->echoed_line++;
        if (blank(src + a, b - a))
            continue;
        if (ev->pending_blank) {
            tr_put(ev, "\n");
            ev->pending_blank = 0;
        }
        /* join continued lines: each '&' (and its comment) becomes one blank */
        char *text = NULL, *comments = NULL;
        size_t tn = 0, cn = 0;
        for (;;) {
            size_t amp, com;
            int more = continued(src + a, b - a, &amp, &com);
            size_t keep = more ? amp : b - a;
            text = xrealloc(text, tn + keep + 2);
            memcpy(text + tn, src + a, keep);
            tn += keep;
            if (!more)
                break;
            text[tn++] = ' ';
            if (com < b - a) {          /* the comment after '&' moves to the end */
                size_t k = b - a - com;
                comments = xrealloc(comments, cn + k + 2);
                comments[cn++] = ' ';
                memcpy(comments + cn, src + a + com, k);
                cn += k;
            }
            if (!line_span(ev->echoed_line + 1, &a, &b))
                break;
            ev->echoed_line++;
            /* the next line's leading blanks are part of the one blank */
            while (a < b && (src[a] == ' ' || src[a] == '\t'))
                a++;
        }
        text = xrealloc(text, tn + cn + 1);
        if (cn)
            memcpy(text + tn, comments, cn);
        text[tn + cn] = 0;
        char num[32];
        snprintf(num, sizeof num, "   (%d) ", ++ev->counter);
        tr_put(ev, num);
        tr_put(ev, text);
        tr_put(ev, "\n");
        free(text);
        free(comments);
    }
}

void tr_response(Eval *ev, const char *name, const char *value)
{
    if (ev->silent)
        return;
    char num[32];
    snprintf(num, sizeof num, "-> (%d) ", ++ev->counter);
    tr_put(ev, num);
    tr_put(ev, name);
    tr_put(ev, " = ");
    tr_put(ev, value);
    tr_put(ev, "\n");
    ev->pending_blank = 1;
}

static void emit_line(void *ctx, const char *name, const char *text) { tr_response(ctx, name, text); }

int tr_responding(Eval *ev) { return ev->want_tr && !ev->silent; }

void tr_respond(Eval *ev, const char *name, ZpLine *value)
{
    if (tr_responding(ev)) {
        const char *was;
        Loc at = diag_current(&was);
        diag_set_current(at, arena_printf("the response of '%s'", name));
        zp_respond(ev->zp, ev->counter + 1, name, value, emit_line, ev);
        diag_set_current(at, was);
    }
}

void tr_redefined(Eval *ev, Sym *s)
{
    if (ev->zp)
        zp_redefined(ev->zp, s);
}

void tr_free(Eval *ev)
{
    zp_free(ev->zp);
    ev->zp = NULL;
}

void tr_finish(Eval *ev)
{
    if (ev->pending_blank) {
        tr_put(ev, "\n");
        ev->pending_blank = 0;
    }
}
