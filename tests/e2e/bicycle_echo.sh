#!/bin/sh
# tier: slow
# issue 25: `mgc --echo` of the Whipple bicycle (inputs/whipple_bicycle.mg, with the ';' that
# mute its largest responses removed) within 2 GB, with the z-lines of language.md 11.1: every
# line at most 20,000 characters, every z defined once before its use (tests/e2e/lib/zcheck.c).
# Written out, its responses are 1.05 GB (the longest line 430 MB).  Prints the time, the
# size of the transcript and the number of z's (no timed test). Under the sanitizers of `make asan`
# (ASAN_OPTIONS set) the address space cannot be capped (ASan reserves terabytes of it), so there
# the 2 GB is checked on the peak resident size that /usr/bin/time reports, when it is installed.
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
if [ -z "${ASAN_OPTIONS:-}" ]; then
    ( ulimit -v 2097152; "$mgc" --no-build --echo bike.mg > echo.txt 2> err.txt )
    rc=$?
elif [ -x /usr/bin/time ]; then
    /usr/bin/time -f '%M' -o rss.txt "$mgc" --no-build --echo bike.mg > echo.txt 2> err.txt
    rc=$?
    kb=$(tail -n 1 rss.txt)
    check "mgc --echo of the bicycle: peak resident size $kb KB within 2 GB" test "$kb" -le 2097152
else
    "$mgc" --no-build --echo bike.mg > echo.txt 2> err.txt
    rc=$?
fi
end=$(date +%s)
check "mgc --echo of the bicycle within 2 GB (exit $rc, $((end - start)) s)" test $rc -eq 0
check "the transcript: lines within 20,000 characters, z's defined before use" ./zcheck echo.txt
echo "bicycle --echo: $((end - start)) s, $(wc -c < echo.txt) bytes, $(grep -c '^-> ([0-9]*) z[0-9]* = ' echo.txt) z's"
exit $fail
