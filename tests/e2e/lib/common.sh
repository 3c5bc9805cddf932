# tests/e2e/lib/common.sh - the start of an end-to-end test, sourced after `set -u`:
#   . "$(dirname "$0")/lib/common.sh"
# top (the source tree; tests/run.sh exports MGC_TOP), mgc (the compiler; MGC), a skip
# (exit 77) when mgc is not built, fail=0, and check DESCRIPTION COMMAND..., which runs
# COMMAND and prints "ok   DESCRIPTION" or "FAIL DESCRIPTION" (setting fail=1).
top=${MGC_TOP:-$(cd "$(dirname "$0")/../.." && pwd)}
mgc=${MGC:-$top/mgc}
[ -x "$mgc" ] || { echo "mgc is not built"; exit 77; }
fail=0
check() {  # check DESCRIPTION COMMAND...
    d=$1; shift
    if "$@"; then echo "ok   $d"; else echo "FAIL $d"; fail=1; fi
}
