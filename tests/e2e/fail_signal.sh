#!/bin/sh
# A run stopped by SIGTERM (or SIGINT, SIGHUP) keeps its rows: the program writes out what
# it has buffered (rows reach the files at most 0.1 s after they are computed), prints the
# two lines of language.md 10.5 with "stopped by SIGTERM", and dies of the signal (exit
# status 143 in the shell).  Every row in orbit.1 and orbit.2 is whole.  Then the same run
# killed by SIGKILL, which nothing can catch: every row but the last is whole, and the last
# may be cut (Linux ends a write(2) short, at a page of the file, when SIGKILL arrives in
# it), without and with --flush.
# (24 million rows: more than the default --max-rows, which it raises.)
set -u
"$MGC" "$MGC_TOP/inputs/orbit.mg" || { echo "FAIL: mgc"; exit 1; }
./orbit -q --no-plot --max-rows 30000000 --set tFinal=4800000 hours 2> err.txt &
pid=$!
sleep 1
kill -TERM $pid
wait $pid
rc=$?
cat err.txt
fail=0
[ $rc -eq 143 ] || { echo "FAIL: exit status $rc (expected 143: killed by SIGTERM)"; fail=1; }
grep -q '^orbit: error at t = .*: stopped by SIGTERM$' err.txt || { echo "FAIL: message"; fail=1; }
grep -q "^orbit: state: r = .*, theta' = " err.txt || { echo "FAIL: state line"; fail=1; }
for k in 1 2; do
    tail -n +6 orbit.$k | awk -v k=$k '
        NR == 1 { nf = NF }
        { if (NF != nf) bad++; for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9]\.[0-9][0-9][0-9][0-9][0-9][0-9]E[-+][0-9]+$/) bad++; n++ }
        END { printf "orbit.%d: %d rows kept, %d damaged\n", k, n, bad; exit bad > 0 || n < 100 }' || fail=1
done
for opt in "" --flush; do
    rm -f orbit.1 orbit.2
    ./orbit -q --no-plot $opt --max-rows 30000000 --set tFinal=4800000 hours 2> /dev/null &
    pid=$!
    sleep 1
    kill -KILL $pid
    wait $pid
    for k in 1 2; do
        tail -n +6 orbit.$k | awk -v k=$k -v o="${opt:-default}" '
            NR == 1 { nf = NF }
            { if (n > 0 && lastbad) bad++
              lastbad = NF != nf; for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9]\.[0-9][0-9][0-9][0-9][0-9][0-9]E[-+][0-9]+$/) lastbad = 1; n++ }
            END { printf "SIGKILL (%s): orbit.%d: %d rows, %d damaged before the last, the last %s\n", o, k, n, bad, lastbad ? "cut" : "whole"; exit bad > 0 || n < 10 }' || fail=1
    done
done
exit $fail
