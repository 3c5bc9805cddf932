# tests/e2e/lib/bad_input.sh - what run_bad_input.sh and run_bad_input_py.sh share (sourced after
# lib/common.sh): builds osc (one run, a table and a plot) and two (two runs, first/ and second/) in
# badin/, enters badin/w, and defines bad DESCRIPTION REGEX PROGRAM ARGS...: ../PROGRAM with ARGS
# exits 2, prints REGEX on one line of standard error, and writes nothing but what $keep names
[ -f "$top/build/libmgrt.a" ] || { echo "libmgrt is not built"; exit 77; }
. "$(dirname "$0")/lib/osc_model.sh"
mkdir -p badin && cd badin || exit 1
osc_model "OutputPlot t s, x' m/s" "ODE() osc" >osc.mg
osc_model "ODE() first/osc" "Input x := 0.2 m" "ODE() second/osc" >two.mg
"$mgc" osc.mg >out.txt 2>err.txt && "$mgc" two.mg >>out.txt 2>>err.txt
check "osc.mg and two.mg build" test $? -eq 0 -a -x osc -a -x two
[ -x osc ] && [ -x two ] || { sed 's/^/     | /' err.txt; exit 1; }
mkdir -p w && cd w || exit 1

# one line on standard error: the program's name, "error:", the message
one_line() { test "$(wc -l <err.txt)" -eq 1 && grep -Eq "$1" err.txt; }
# the directory holds only the files the test put there (out.txt, err.txt, and $keep)
keep=""
untouched() {
    left=$(find . -mindepth 1 | sed 's|^\./||' | grep -Ev '^(out|err)\.txt$' | sort | tr '\n' ' ')
    test "$left" = "$keep"
}
bad() {  # bad DESCRIPTION REGEX PROGRAM ARGS...: exit 2, REGEX on one line, nothing written
    what=$1; re=$2; prog=$3; shift 3
    "../$prog" -q --no-plot "$@" >out.txt 2>err.txt
    rc=$?
    check "$prog $what: exit 2 ($rc)" test $rc -eq 2
    check "$prog $what: one line /$re/" one_line "$re"
    check "$prog $what: nothing written" untouched
    one_line "$re" || sed 's/^/     | /' err.txt
    untouched || echo "     | left: $left"
}
