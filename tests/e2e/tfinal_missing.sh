#!/bin/sh
# tests/e2e/tfinal_missing.sh - language.md 10.1: a written ODE statement without tFinal is a
# missing value like any other: a warning at the ODE statement, the program is written and built,
# and it refuses to start without --set tFinal=...; with it, tStep defaults to (tFinal-tInitial)/100
# and x' = -x gives x(2 s) = exp(-2).
set -u
printf "Variable x'\nx' = -x\nInput x = 1\nODE() decay\n" > decay.mg
"$MGC" decay.mg 2> err.txt || { echo "FAIL: mgc exit $?"; cat err.txt; exit 1; }
want="decay.mg:4:1: warning: tFinal is not given; the program needs --set tFinal=VALUE"
[ "$(grep -c ': warning: ' err.txt)" = 1 ] && grep -qxF "$want" err.txt || { echo "FAIL: diagnostics"; cat err.txt; exit 1; }
./decay > out.txt 2> run.err; rc=$?
[ $rc -eq 2 ] || { echo "FAIL: ./decay without tFinal exits $rc, not 2"; cat run.err; exit 1; }
grep -qF "decay: error: no value for tFinal (s); give each with --set NAME=VALUE [unit]" run.err \
    || { echo "FAIL: message"; cat run.err; exit 1; }
[ -e decay.1 ] && { echo "FAIL: decay.1 written without tFinal"; exit 1; }
./decay --set tFinal=2 > out.txt || { echo "FAIL: ./decay --set tFinal=2"; exit 1; }
awk '!/^ *[-a-zA-Z(%]/ && NF == 2 { n++; t = $1; x = $2 }
     END { d = x - exp(-2); if (d < 0) d = -d
           printf "%d rows, last t = %g, x = %.7g, exp(-2) = %.7g, |difference| %.1e (limit 1e-6)\n", n, t, x, exp(-2), d
           exit !(n == 101 && t == 2 && d < 1e-6) }' decay.1
