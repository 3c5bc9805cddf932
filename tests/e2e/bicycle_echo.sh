#!/bin/sh
# tier: slow
# issue 25: `mgc --echo` of the Whipple bicycle (inputs/whipple_bicycle.mg, with the ';' that
# mute its largest responses removed) within 2 GB, with the z-lines of language.md 11.1: every
# line at most 20,000 characters, every z defined once before its use (tests/e2e/lib/zcheck.c).
# Written out, its responses are 1.05 GB (the longest line 430 MB).  Prints the time, the
# size of the transcript and the number of z's (no timed test).
set -u
. "$(dirname "$0")/lib/common.sh"
bike="$top/inputs/whipple_bicycle.mg"
[ -f "$bike" ] || { echo "no inputs/whipple_bicycle.mg"; exit 77; }
cc=${CC:-cc}
$cc -O2 -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -o zcheck "$top/tests/e2e/lib/zcheck.c" -lm ||
    { echo "FAIL: zcheck does not build"; exit 1; }
sed 's/)[ ]*;[ ]*\(%.*\)\{0,1\}$/)/; s/\(=[^%]*[^ %]\)[ ]*;[ ]*\(%.*\)\{0,1\}$/\1/' "$bike" > bike.mg
n=$(grep -c ';[ ]*\(%.*\)\{0,1\}$' bike.mg)
check "no statement of bike.mg ends with ';' ($n left)" test "$n" -eq 0
start=$(date +%s)
( ulimit -v 2097152; "$mgc" --no-build --echo bike.mg > echo.txt 2> err.txt )
rc=$?
end=$(date +%s)
check "mgc --echo of the bicycle within 2 GB (exit $rc, $((end - start)) s)" test $rc -eq 0
check "the transcript: lines within 20,000 characters, z's defined before use" ./zcheck echo.txt
echo "bicycle --echo: $((end - start)) s, $(wc -c < echo.txt) bytes, $(grep -c '^-> ([0-9]*) z[0-9]* = ' echo.txt) z's"
exit $fail
