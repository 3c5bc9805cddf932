/* runtime/mgrt_fail.c - mgrt_fail(): how model functions report that they cannot go on.
 * Kept apart from mgrt_main so that a model embedded in another program (mgc --no-main)
 * links with libmgrt without CVODE. */
#include "mgrt_int.h"

#include <stdio.h>

/* {==== mgrt_fail: the only global state, reset by every mgrt_main ==== */
static char fail_reason[MGRT_REASON_MAX];
static int fail_pending;

void mgrt_fail(const char *reason)
{
    snprintf(fail_reason, sizeof fail_reason, "%s", reason ? reason : "the model failed");
    fail_pending = 1;
}

void mgrt_reset_fail(void)
{
    fail_reason[0] = '\0';
    fail_pending = 0;
}

int mgrt_fail_pending(void) { return fail_pending; }
const char *mgrt_fail_text(void) { return fail_reason; }
/* }==== */
