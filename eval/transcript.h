/* eval/transcript.h - the transcript of --echo and Save (language.md 11.1): the script's lines
 * echoed, each response `-> (n) NAME = VALUE`. */
#ifndef MGC_EVAL_TRANSCRIPT_H
#define MGC_EVAL_TRANSCRIPT_H

#include "eval_int.h"

void tr_echo_through(Eval *ev, int line);
void tr_response(Eval *ev, const char *name, const char *value);
void tr_finish(Eval *ev);
void tr_put(Eval *ev, const char *s);

#endif
