/* parser/diag.h - diagnostics: `file:line:col: error: message`, then the
 * source line and a caret line under the offending range (language.md,
 * "Diagnostics").  One module for every stage. */
#ifndef MGC_DIAG_H
#define MGC_DIAG_H

#include "base.h"

typedef struct Loc {
    int line, col;                  /* 1-based, of the first character */
    int off;                        /* byte offset of the first character */
    int end;                        /* byte offset one past the last character */
} Loc;

extern const Loc loc_none;

void diag_init(const char *filename, const char *text, size_t len);
const char *diag_filename(void);
const char *diag_source(void);      /* the whole source text */

void diag_error(Loc loc, const char *fmt, ...) MG_PRINTF(2, 3);
void diag_warning(Loc loc, const char *fmt, ...) MG_PRINTF(2, 3);
void diag_note(Loc loc, const char *fmt, ...) MG_PRINTF(2, 3);

/* Dimension diagnostics come after all others, in line order (language.md 9.6):
 * they are queued here and printed by diag_flush_deferred(). warn != 0 makes
 * them warnings. */
void diag_defer(Loc loc, int warn, const char *fmt, ...) MG_PRINTF(3, 4);
/* on: diag_error, diag_warning and diag_defer report nothing (a statement that an earlier
 * ODE statement already checked, language.md 10.3, is read again for the next run) */
void diag_mute(int on);
int diag_muted(void);                /* diag_mute's state, to restore it */
void diag_flush_deferred(void);
/* Diagnostics come in the order of the statements that cause them (language.md,
 * "Diagnostics"), but the parser reads the whole file before eval runs a statement: with
 * diag_hold(1) (parse_file) diagnostics are held, in order; diag_release(off) prints those
 * before byte offset off (and those without a position), counted then among the 20 errors.
 * Eval releases, before each statement, those up to its end, and the rest after the last. */
void diag_hold(int on);
void diag_release(int off);

/* The did-you-mean hint (language.md, "Diagnostics"): the first of the n candidates
 * nearest to word within two edits (insertions, deletions, substitutions and swaps of
 * neighbours), case ignored, and within half the word's length (not 'cos' for 'foo');
 * NULL if none is that near or word is one of them. */
const char *diag_nearest(const char *word, const char *const *cands, int n);
/* "; did you mean 'X'?" for diag_nearest's answer, or "" */
const char *diag_hint(const char *word, const char *const *cands, int n);

/* What mgc is working on, for a diagnostic that arises where no expression's position is
 * known (the memory budget, base.h): the statement at loc, or what (NULL: "the statement":
 * "the model of 'pend'", "the C of 'pend'", "the response of 'x'").  diag_set_what keeps loc. */
void diag_set_current(Loc loc, const char *what);
void diag_set_what(const char *what);
Loc  diag_current(const char **what);

int  diag_error_count(void);
int  diag_too_many(void);           /* mgc stops after 20 errors */

#endif
