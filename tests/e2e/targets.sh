#!/bin/sh
# tier: slow
# tests/e2e/targets.sh - NAME.m under GNU Octave and NAME.py under /usr/bin/python3 write the
# tables of the C program (language.md 10.6): for every script of inputs/ with an ODE, the
# same header lines, rows and print times, and values within 1e-5 of each column's largest
# (or of the C program's own integration error, lib/tables_agree.sh); each file is run
# with the options of the C run (-q, no plots).  A script of several ODE statements (10.3)
# is one program in each target: every run's tables (correct/fourbar.1 ...) are compared.
set -u
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/targets.sh"
fail=0; n=0; nsi=0; nruns=0
for f in "$top"/inputs/*.mg; do
    b=$(basename "$f" .mg)
    mkdir -p "$b" && cd "$b" || exit 1
    if ! "$mgc" "$f" >/dev/null 2>mgc.err; then echo "FAIL $b: mgc"; cat mgc.err; fail=1; cd ..; continue; fi
    prog=$(ls -F | sed -n 's/\*$//p' | head -1)
    if [ -z "$prog" ]; then cd ..; continue; fi     # no ODE statement: no program
    n=$((n+1))
    ./"$prog" -q --no-plot >/dev/null 2>c.err || { echo "FAIL $b: the C program"; cat c.err; fail=1; cd ..; continue; }
    tables=$(find . -type f | sed 's|^\./||' | grep -E '\.[0-9]+$' | sort)    # NAME.1 ..., correct/fourbar.1 ...
    rel=$(sed -n 's/.*relError = \([^,]*\).*/\1/p' "$prog.c" | head -1)
    "$mgc" -o "$prog.m" "$f" 2>m.err && "$mgc" -o "$prog.py" "$f" 2>py.err; rc=$?
    [ $rc -eq 0 ] || { echo "FAIL $b: mgc -o"; cat m.err py.err; fail=1; cd ..; continue; }
    grep -qi "^ *SolveSetInput" "$f" && nsi=$((nsi+1))        # solved at start in all three (10.7)
    [ "$(grep -ci "^ *ODE *(" "$f")" -gt 1 ] && nruns=$((nruns+1))   # one program of several runs (10.3)
    tight_rel=$(awk -v x="${rel:-1e-8}" 'BEGIN { v = x / 1000; printf "%.17g\n", (v > 1e-15 ? v : 1e-15) }')
    abs=$(sed -n 's/.*\.absError = \([^,]*\).*/\1/p' "$prog.c" | head -1)
    tight_abs=$(awk -v x="${abs:-1e-8}" 'BEGIN { v = x / 1000; printf "%.17g\n", (v > 1e-17 ? v : 1e-17) }')
    ./"$prog" -q --no-plot --out tight --set relError="$tight_rel" --set absError="$tight_abs" >/dev/null 2>&1
    mkdir -p m py && cp "$prog.m" m/ && cp "$prog.py" py/
    (cd py && $py "$prog.py" -q --no-plot >out 2>err; echo $? >rc) &
    (cd m && octave --no-gui --norc --eval "exit($prog('quiet', true, 'plot', false))" >out 2>err; echo $? >rc)
    wait
    for k in $tables; do
        for t in m py; do
            if [ "$(cat $t/rc)" != 0 ]; then echo "FAIL $b $t: exit $(cat $t/rc)"; tail -5 $t/err; fail=1; continue; fi
            r=$(sh "$top/tests/e2e/lib/tables_agree.sh" "$k" "$t/$k" "tight/$k" "${abs:-1e-8}") || fail=1
            echo "$b: $t/$k $r"
        done
    done
    cd ..
done
echo "$n scripts with an ODE, each in C, Octave and Python ($nsi with SolveSetInput, $nruns with several runs)"
[ $n -gt 0 ] && exit $fail
exit 1
