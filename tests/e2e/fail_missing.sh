#!/bin/sh
# tests/e2e/fail_missing.sh - language.md 10.1 and 10.5: a constant without a value and a state
# without an initial value do not stop mgc (one warning each, at the declaration, exit 0), but the
# program refuses to start without them: one line `NAME: error: no value for ...`, exit 2, no file
# written. With --set it runs.
set -u
. "$(dirname "$0")/lib/common.sh"
[ -f "$top/build/libmgrt.a" ] || { echo "build/libmgrt.a is not built"; exit 77; }
only_files() {  # only_files NAME...: the directory holds exactly these files
    test "$(ls -A | sort | tr '\n' ' ')" = "$(printf '%s\n' "$@" | sort | tr '\n' ' ')"
}

cat > decay.mg <<'EOF2'
Constant k
Variable x''
x'' = -k*x
Input x = 0.1 m, tFinal = 1 s, tStep = 0.1 s
ODE() decay
EOF2
"$mgc" decay.mg >out.txt 2>err.txt
rc=$?
check "mgc exits 0 with unvalued names" test $rc -eq 0
grep -E '^decay\.mg:[0-9]+:[0-9]+: ' err.txt | sort >diag.txt
printf '%s\n' "decay.mg:1:10: warning: 'k' has no value; the program needs --set k=VALUE" \
              "decay.mg:2:10: warning: 'x'' has no value; the program needs --set x'=VALUE" >want.txt
check "one warning per name, at its declaration (10.1)" cmp -s want.txt diag.txt
[ $fail -eq 0 ] || { cat err.txt; }
check "the program is built" test -x decay
mkdir run && cd run || exit 1

../decay >out.txt 2>err.txt
rc=$?
check "without --set: exit 2" test $rc -eq 2
check "without --set: the missing-values line" \
    test "$(cat err.txt)" = "decay: error: no value for k (unknown unit), x' (m/s); give each with --set NAME=VALUE [unit]"
check "without --set: nothing on stdout" test ! -s out.txt
check "without --set: no file written" only_files out.txt err.txt

../decay --set k=4 >out.txt 2>err.txt
rc=$?
check "--set k only: exit 2, naming x' alone" \
    test $rc -eq 2 -a "$(cat err.txt)" = "decay: error: no value for x' (m/s); give each with --set NAME=VALUE [unit]"
check "--set k only: no file written" only_files out.txt err.txt

../decay -q --no-plot --set k=4 --set "x'=0 m/s" >out.txt 2>err.txt
rc=$?
check "--set k=4 --set \"x'=0 m/s\": exit 0, quiet" test $rc -eq 0 -a ! -s out.txt -a ! -s err.txt
check "decay.1 has 11 rows" test "$(tail -n +6 decay.1 2>/dev/null | wc -l)" -eq 11
check "first row: t = 0, x = 0.1" test "$(sed -n 6p decay.1)" = "  0.000000E+00   1.000000E-01   0.000000E+00 "
# x'' = -4 x, x(0) = 0.1, x'(0) = 0: x(1) = 0.1 cos(2)
check "last row: x(1) = 0.1*cos(2)" awk 'NR == 16 { d = $2 - 0.1*cos(2); exit !(d < 1e-6 && d > -1e-6) }' decay.1

../decay -q --no-plot --set k=4 --set "x'=0" cm/s >out.txt 2>err.txt
check "--set with the unit as the next argument: exit 0" test $? -eq 0
../decay -q --no-plot --set k=abc --set "x'=0" >out.txt 2>err.txt
rc=$?
check "--set k=abc: exit 2, one line" test $rc -eq 2 -a "$(wc -l <err.txt)" -eq 1
check "--set k=abc: says it is not a number" grep -q "^decay: error: --set k: 'abc' is not a number" err.txt
exit $fail
