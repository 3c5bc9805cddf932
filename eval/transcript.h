/* eval/transcript.h - the transcript of --echo and Save (language.md 11.1): the script's lines
 * echoed, each response `-> (n) NAME = VALUE`. */
#ifndef MGC_EVAL_TRANSCRIPT_H
#define MGC_EVAL_TRANSCRIPT_H

#include "eval_int.h"

void tr_echo_through(Eval *ev, int line);
void tr_response(Eval *ev, const char *name, const char *value);
/* The response `name = value` of the statement being run (none for a statement ending with
 * ';'), with the z-lines before it that a line of more than 20,000 characters needs (11.1). */
void tr_respond(Eval *ev, const char *name, ZpLine *value);
int  tr_responding(Eval *ev);               /* a response would be written: build its value */
void tr_redefined(Eval *ev, Sym *s);        /* s is defined again: the z's built from it go */
void tr_free(Eval *ev);
void tr_finish(Eval *ev);
void tr_put(Eval *ev, const char *s);

#endif
