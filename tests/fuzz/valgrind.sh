#!/bin/sh
# tests/fuzz/valgrind.sh "VALGRIND" - `make valgrind`: mgc and generated programs under
# valgrind (VALGRIND is the command with its options, from the Makefile).
#   mgc on every inputs/*.mg (builds the program) and on every tests/errors/*.mg (errors,
#   warnings): no valgrind error and no leak; then the programs of inputs/*.mg, spring.mg
#   (with --set), blowup.mg (a run-time failure, exit 1) and spring without --set (exit 2).
# valgrind's own error status is 99, so that it cannot be mistaken for mgc's 1 or 2.
set -u
vg="$1 --error-exitcode=99"
top=$(cd "$(dirname "$0")/../.." && pwd)
work="$top/build/valgrind"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 2
fail=0; n=0
run() {  # run WANT LABEL COMMAND...: WANT is the exit status expected
    want=$1; label=$2; shift 2
    n=$((n+1))
    $vg "$@" >out.txt 2>err.txt
    rc=$?
    if [ $rc -ne "$want" ]; then
        echo "FAIL valgrind $label: exit $rc, expected $want"; grep -v '^ *$' err.txt | head -30; fail=1
    fi
}
for f in "$top"/inputs/*.mg; do
    [ -e "$f" ] || continue
    run 0 "mgc $(basename "$f")" "$top/mgc" "$f"
done
for f in "$top"/tests/errors/*.mg; do
    [ -e "$f" ] || continue
    want=1
    args=""
    if [ -f "${f%.mg}.expect" ]; then
        w=$(sed -n 's/^# *exit *//p' "${f%.mg}.expect" | head -1); [ -n "$w" ] && want=$w
        args=$(sed -n 's/^# *args *//p' "${f%.mg}.expect" | head -1)   # as tests/e2e/errors.sh reads it
    fi
    # shellcheck disable=SC2086
    cp "$f" . && run "$want" "mgc $(basename "$f")" "$top/mgc" --no-build $args "$(basename "$f")"
    rm -f ./*.c
done
for f in "$top"/inputs/*.mg; do
    p=$(basename "$f" .mg)
    [ -x "$p" ] && run 0 "./$p" "./$p" -q --no-plot
done
for s in spring blowup; do
    run 0 "mgc $s.mg" "$top/mgc" "$top/tests/fuzz/seeds/$s.mg"
done
run 0 "./spring --set k=40" ./spring -q --no-plot --set "k=40 N/m"
run 2 "./spring without k" ./spring -q --no-plot
run 1 "./blowup" ./blowup -q --no-plot
if [ $fail -ne 0 ]; then echo "valgrind: FAILED"; exit 1; fi
echo "valgrind: $n runs clean (no errors, no leaks)"
