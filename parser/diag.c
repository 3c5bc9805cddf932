/* parser/diag.c - see diag.h. */
#include "diag.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const Loc loc_none = {0, 0, 0, 0};

static const char *filename = "";
static const char *source = "";
static size_t source_len;
static int nerrors;
static int muted;

enum { MAX_ERRORS = 20 };

void diag_init(const char *name, const char *text, size_t len)
{
    filename = name;
    source = text;
    source_len = len;
    nerrors = 0;
}

const char *diag_filename(void) { return filename; }
const char *diag_source(void) { return source; }
int diag_error_count(void) { return nerrors; }

static Loc cur_loc;
static const char *cur_what;
void diag_set_current(Loc loc, const char *what) { cur_loc = loc; cur_what = what; }
void diag_set_what(const char *what) { cur_what = what; }
Loc diag_current(const char **what)
{
    *what = cur_what;
    return cur_loc;
}
int diag_too_many(void) { return nerrors >= MAX_ERRORS; }

/* The source line that holds loc, and a caret line under [off, end). */
static void excerpt(Loc loc)
{
    if (loc.line <= 0 || (size_t)loc.off > source_len)
        return;
    size_t start = (size_t)loc.off;
    while (start > 0 && source[start - 1] != '\n')
        start--;
    size_t stop = (size_t)loc.off;
    while (stop < source_len && source[stop] != '\n' && source[stop] != '\r')
        stop++;
    fprintf(stderr, "%.*s\n", (int)(stop - start), source + start);
    for (size_t i = start; i < (size_t)loc.off; i++)
        fputc(source[i] == '\t' ? '\t' : ' ', stderr);
    size_t end = loc.end > loc.off ? (size_t)loc.end : (size_t)loc.off + 1;
    if (end > stop)
        end = stop > (size_t)loc.off ? stop : (size_t)loc.off + 1;
    for (size_t i = (size_t)loc.off; i < end; i++)
        fputc('^', stderr);
    fputc('\n', stderr);
}

static void report(Loc loc, const char *kind, const char *fmt, va_list ap)
{
    if (loc.line > 0)
        fprintf(stderr, "%s:%d:%d: %s: ", filename, loc.line, loc.col, kind);
    else
        fprintf(stderr, "%s: %s: ", filename, kind);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    excerpt(loc);
}

void diag_mute(int on) { muted = on; }
int diag_muted(void) { return muted; }

/* the diagnostics held while diag_hold(1) (the parser's), in the order made */
typedef struct Held { Loc loc; const char *kind; char *msg; } Held;
static Held *held;
static int nheld, capheld, holding, released;

static char *format(const char *fmt, va_list ap)
{
    va_list aq;
    va_copy(aq, ap);
    int n = vsnprintf(NULL, 0, fmt, aq);
    va_end(aq);
    char *msg = arena_alloc((size_t)n + 1);
    vsnprintf(msg, (size_t)n + 1, fmt, ap);
    return msg;
}

static void hold(Loc loc, const char *kind, const char *fmt, va_list ap)
{
    if (nheld == capheld) {
        capheld = capheld ? 2 * capheld : 16;
        held = xrealloc(held, (size_t)capheld * sizeof *held);
    }
    held[nheld++] = (Held){loc, kind, format(fmt, ap)};
}

static void error_v(Loc loc, const char *fmt, va_list ap)
{
    if (nerrors >= MAX_ERRORS || muted)
        return;
    if (holding) {
        hold(loc, "error", fmt, ap);
        return;
    }
    report(loc, "error", fmt, ap);
    if (++nerrors == MAX_ERRORS)
        fprintf(stderr, "%s: note: too many errors; stopping after %d\n", filename, MAX_ERRORS);
}

void diag_error(Loc loc, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    error_v(loc, fmt, ap);
    va_end(ap);
}

void diag_warning(Loc loc, const char *fmt, ...)
{
    if (muted)
        return;
    va_list ap;
    va_start(ap, fmt);
    if (holding)
        hold(loc, "warning", fmt, ap);
    else
        report(loc, "warning", fmt, ap);
    va_end(ap);
}

void diag_note(Loc loc, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (holding)
        hold(loc, "note", fmt, ap);
    else
        report(loc, "note", fmt, ap);
    va_end(ap);
}

void diag_hold(int on)
{
    holding = on;
    if (on) {
        free(held);
        held = NULL;
        nheld = capheld = released = 0;
    }
}

void diag_release(int off)
{
    for (; released < nheld && (held[released].loc.line <= 0 || held[released].loc.off < off); released++) {
        const Held *h = &held[released];
        if (!strcmp(h->kind, "error"))
            diag_error(h->loc, "%s", h->msg);
        else if (!strcmp(h->kind, "warning"))
            diag_warning(h->loc, "%s", h->msg);
        else if (released > 0 && !strcmp(held[released - 1].kind, "error") && nerrors >= MAX_ERRORS)
            continue;                   /* the note of an error dropped */
        else
            diag_note(h->loc, "%s", h->msg);
    }
}

typedef struct Deferred { Loc loc; int warn; int seq; char *msg; } Deferred;
static Deferred *deferred;
static int ndeferred, capdeferred;

void diag_defer(Loc loc, int warn, const char *fmt, ...)
{
    if (muted)
        return;
    if (ndeferred == capdeferred) {
        capdeferred = capdeferred ? 2 * capdeferred : 16;
        deferred = xrealloc(deferred, (size_t)capdeferred * sizeof *deferred);
    }
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    char *msg = arena_alloc((size_t)n + 1);
    va_start(ap, fmt);
    vsnprintf(msg, (size_t)n + 1, fmt, ap);
    va_end(ap);
    deferred[ndeferred] = (Deferred){loc, warn, ndeferred, msg};
    ndeferred++;
}

static int by_position(const void *a, const void *b)
{
    const Deferred *x = a, *y = b;
    if (x->loc.off != y->loc.off)
        return x->loc.off < y->loc.off ? -1 : 1;
    return x->seq - y->seq;
}

void diag_flush_deferred(void)
{
    if (!ndeferred)
        return;
    qsort(deferred, (size_t)ndeferred, sizeof *deferred, by_position);
    int noted = 0;
    for (int i = 0; i < ndeferred; i++) {
        Deferred *d = &deferred[i];
        const Deferred *p = i ? &deferred[i - 1] : NULL;
        if (p && p->loc.off == d->loc.off && p->loc.end == d->loc.end && p->warn == d->warn && !strcmp(p->msg, d->msg))
            continue;               /* the same check made twice (two ODE statements read one Output list) */
        if (d->warn) {
            diag_warning(d->loc, "%s", d->msg);
        } else {
            diag_error(d->loc, "%s", d->msg);
            if (!noted) {
                diag_note(d->loc, "the check can be relaxed with --units=warn");
                noted = 1;
            }
        }
    }
    free(deferred);
    deferred = NULL;
    ndeferred = capdeferred = 0;
}

/* optimal string alignment distance, case ignored, capped at 3 */
static int edit_distance(const char *a, const char *b)
{
    size_t n = strlen(a), m = strlen(b);
    if (n > 64 || m > 64 || (n > m ? n - m : m - n) > 2)
        return 3;
    int d[65][65];
    for (size_t i = 0; i <= n; i++)
        d[i][0] = (int)i;
    for (size_t j = 0; j <= m; j++)
        d[0][j] = (int)j;
    for (size_t i = 1; i <= n; i++)
        for (size_t j = 1; j <= m; j++) {
            int ca = tolower((unsigned char)a[i - 1]), cb = tolower((unsigned char)b[j - 1]);
            int v = d[i - 1][j - 1] + (ca != cb);
            if (d[i - 1][j] + 1 < v)
                v = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < v)
                v = d[i][j - 1] + 1;
            if (i > 1 && j > 1 && ca == tolower((unsigned char)b[j - 2]) &&
                tolower((unsigned char)a[i - 2]) == cb && d[i - 2][j - 2] + 1 < v)
                v = d[i - 2][j - 2] + 1;
            d[i][j] = v;
        }
    return d[n][m] < 3 ? d[n][m] : 3;
}

const char *diag_nearest(const char *word, const char *const *cands, int n)
{
    const char *best = NULL;
    int bd = 3;
    for (int i = 0; i < n; i++) {
        if (!cands[i])
            continue;
        int d = edit_distance(word, cands[i]);
        if (d == 0)
            return NULL;
        if (2 * d > (int)strlen(word))
            continue;                   /* 'foo' is not a misspelt 'cos' */
        if (d < bd) {
            bd = d;
            best = cands[i];
        }
    }
    return best;
}

const char *diag_hint(const char *word, const char *const *cands, int n)
{
    const char *c = diag_nearest(word, cands, n);
    return c ? arena_printf("; did you mean '%s'?", c) : "";
}
