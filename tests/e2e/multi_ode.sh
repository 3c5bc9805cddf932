#!/bin/sh
# tests/e2e/multi_ode.sh - several ODE statements in one file (language.md 10.3, issue 15): each
# ODE statement runs the model as it stands there; one program named after the file performs
# every run in order; --run NAME, --set for every run (over an `Input :=`), NAME with a
# directory (below --out DIR), missing values checked for every run before any file is written,
# and the warning after the last ODE only.
set -u
. "$(dirname "$0")/lib/common.sh"
has() { grep -qF -- "$2" "$1"; }
row1() { sed -n 6p "$1" | awk '{print $2}'; }     # x at t = 0

# a spring and mass; the force of the second run has a constant pull F1 more
body='Constant k = 4 N/m, m = 1 kg, F1 = 1 N
Variable x'"''"'
Input x = 0.1 m, x'"'"' = 0 m/s, tFinal = 2 sec, tStep = 0.1 sec
Output t sec, x m, Force N'
soft='Force = -k*x
x'"''"' = Force/m'
hard='Force := -k*x - F1
x'"''"' := Force/m'

mkdir -p two one1 one2
printf '%s\n%s\nODE() soft\n%s\nInput x := 0.2 m\nODE() hard\n' "$body" "$soft" "$hard" > two/runs.mg
printf '%s\n%s\nODE() soft\n' "$body" "$soft" > one1/soft.mg
printf '%s\n%s\n%s\nInput x := 0.2 m\nODE() hard\n' "$body" "$soft" "$hard" > one2/hard.mg
(cd two && "$mgc" runs.mg 2>err.txt) && (cd one1 && "$mgc" soft.mg 2>/dev/null) && (cd one2 && "$mgc" hard.mg 2>/dev/null)
check "the three scripts compile" test -x two/runs -a -x one1/soft -a -x one2/hard
check "no warning for the statements between the two ODE statements" test ! -s two/err.txt
check "the program is named after the file (no ./soft or ./hard from runs.mg)" test ! -e two/soft -a ! -e two/hard
(cd two && ./runs >out.txt) && (cd one1 && ./soft -q) && (cd one2 && ./hard -q)
check "run 1 writes soft.1, equal to the one-ODE script's" cmp -s two/soft.1 one1/soft.1
check "run 2 writes hard.1 (force changed), equal to the one-ODE script's" cmp -s two/hard.1 one2/hard.1
check "the two runs differ" sh -c '! cmp -s two/soft.1 two/hard.1'
# the closed forms: x = 0.1 cos 2t, and x = -0.25 + 0.45 cos 2t (x'' = -4x - 1)
check "run 1 at t = 1: x = 0.1 cos 2" awk 'NR == 16 { d = $2 - 0.1*cos(2); exit !(d < 1e-6 && d > -1e-6) }' two/soft.1
check "run 2 at t = 1: x = -0.25 + 0.45 cos 2" awk 'NR == 16 { d = $2 - (-0.25 + 0.45*cos(2)); exit !(d < 1e-6 && d > -1e-6) }' two/hard.1
check "standard output: both first tables, in order" test "$(grep -c '^%       t' two/out.txt)" -eq 2
rm -f two/soft.1 two/hard.1
(cd two && ./runs -q --run hard)
check "--run hard performs that run only" test -e two/hard.1 -a ! -e two/soft.1
(cd two && ./runs -q --set x=0.3)
check "--set x=0.3 replaces the Input value of run 1" test "$(row1 two/soft.1)" = "3.000000E-01"
check "--set x=0.3 replaces the 'Input x := 0.2 m' of run 2" test "$(row1 two/hard.1)" = "3.000000E-01"
(cd two && ./runs --run nope >/dev/null 2>err.txt)
check "--run of an unknown NAME: exit 2" test $? -eq 2
check "--run of an unknown NAME: the runs listed" has two/err.txt "runs: error: --run: there is no run 'nope'; the runs are soft, hard"
(cd two && ./runs --set zz=1 >/dev/null 2>err.txt)
check "--set of a name no run has: exit 2" test $? -eq 2
check "  ... the program's message" has two/err.txt "runs: error: --set: 'zz' is not a constant, a state or an integration parameter of runs"
(cd two && ./runs --bogus >/dev/null 2>err.txt)
check "an unknown option: exit 2, the program's message" test $? -eq 2 -a "$(cat two/err.txt)" = "runs: error: unknown option '--bogus'; see --help"

# NAME with a directory, below --out; the warning after the last ODE only; a missing value of
# the second run stops the program before the first run writes anything
mkdir -p dirs && cd dirs || exit 1
cat > fourruns.mg <<'EOF2'
Constant k = 1 1/s^2, c
Variable x''
x'' = -k*x
Input x = 1 m, x' = 0 m/s, tFinal = 1 sec
ODE() correct/Data
Input x := 2 m
ODE() wrong/deep/Data
x'' := -k*x - c*x'
ODE() damped
Output x
EOF2
"$mgc" fourruns.mg 2>err.txt
check "a script with directories compiles" test -x fourruns
check "the warning after the last ODE, once" test "$(grep -c 'warning: statement after ODE' err.txt)" -eq 1
check "  ... on the last run's name" has err.txt "fourruns.mg:10:1: warning: statement after ODE has no effect on 'damped'"
check "the missing value of run 3 is announced once" test "$(grep -c "'c' has no value" err.txt)" -eq 1
./fourruns -q >out.txt 2>err2.txt
check "c missing in run 3: exit 2" test $? -eq 2
check "  ... with the message of 10.5, for that run" test "$(cat err2.txt)" = "damped: error: no value for c (unknown unit); give each with --set NAME=VALUE [unit]"
check "  ... and no run wrote a file" test ! -e correct -a ! -e wrong -a ! -e damped.1
./fourruns -q --set c=0.5 --out res
check "--out res: res/correct/Data.1" test -s res/correct/Data.1
check "--out res: res/wrong/deep/Data.1 (directories created)" test -s res/wrong/deep/Data.1
check "--out res: res/damped.1" test -s res/damped.1
check "the table's first line names the run" test "$(head -1 res/wrong/deep/Data.1)" = "% FILE: wrong/deep/Data.1"
check "run 2 starts at x = 2" test "$(row1 res/wrong/deep/Data.1)" = "2.000000E+00"
cd ..

# a single ODE statement whose NAME holds a directory: the program is named after the file
mkdir -p single && cd single || exit 1
cat > pend.mg <<'EOF2'
Variable x'
x' = -x
Input x = 1, tFinal = 1
ODE() out/pend
EOF2
"$mgc" pend.mg 2>/dev/null
check "ODE() out/pend builds ./pend named after the file" test -x pend
./pend -q && check "  ... which writes out/pend.1" test -s out/pend.1
cat > bad.mg <<'EOF2'
Variable x'
x' = -x
Input x = 1, tFinal = 1
ODE() /tmp/abs
EOF2
"$mgc" bad.mg 2>err.txt
check "an absolute ODE name: exit 1" test $? -eq 1
check "  ... with the message of 10.3" has err.txt "bad.mg:4:7: error: ODE name '/tmp/abs' must be a relative path without '..'"
cd ..
# ODE() bmi then ODE() bmi.m, as a course sample hands its students both (10.3): one run, the
# C program performs it and the MATLAB function is written beside it; a statement between them
# makes them two runs of two targets: an error
mkdir -p twin && cd twin || exit 1
printf "Variable x'\nx' = -2*x\nInput x = 1, tFinal = 1, tStep = 0.5\nOutput t, x\nODE() bmi\nODE() bmi.m\n" > bmi.mg
"$mgc" bmi.mg 2>err.txt; rc=$?
check "ODE() bmi, ODE() bmi.m: exit 0 (got $rc), no diagnostic" test $rc -eq 0 -a ! -s err.txt
check "  ... ./bmi and bmi.m (function bmi), no bmi.mg program of runs" \
    sh -c 'test -x bmi -a -s bmi.m && grep -q "^function .*= *bmi(" bmi.m && test "$(ls | sort | tr "\n" " ")" = "bmi bmi.c bmi.m bmi.mg err.txt "'
./bmi -q --no-plot
check "  ... ./bmi performs the one run: bmi.1, x(1) = exp(-2)" \
    awk 'NR > 5 && $1 == "1.000000E+00" { d = $2 - exp(-2); ok = d * d < 1e-12 } END { exit !ok }' bmi.1
check "  ... bmi.m holds the same model" grep -q "2\*x\|2 \* x" bmi.m
printf "Variable x'\nx' = -2*x\nInput x = 1, tFinal = 1\nODE() bmi\nInput x := 2\nODE() bmi.m\n" > two.mg
"$mgc" two.mg 2>err.txt; rc=$?
check "ODE() bmi, Input x := 2, ODE() bmi.m: exit 1 (got $rc)" test $rc -eq 1
check "  ... two.mg:6:7: error: 'bmi.m' needs the target of the earlier runs (C); ..." \
    has err.txt "two.mg:6:7: error: 'bmi.m' needs the target of the earlier runs (C); write each target's runs in a script of its own"
printf "Variable x'\nx' = -2*x\nInput x = 1, tFinal = 1\nODE() bmi\nODE() bmi.m\n" > other.mg
"$mgc" -o one.m other.mg 2>err.txt; rc=$?
check "-o one.m: both are runs of one.m (exit $rc)" sh -c "test $rc -eq 1 && grep -q 'already writes' err.txt"
cd ..
# a statement before two ODE statements is checked once: one message, not one per run
mkdir -p once && cd once || exit 1
cat > once.mg <<'EOF2'
Variable x''
x'' = -x
Input x = 1 m, x'' = 3, tFinal = 1
Output x kg
ODE() a
ODE() b
EOF2
"$mgc" once.mg 2>err.txt
check "the Input error once" test "$(grep -c "error: 'x''' is not a state" err.txt)" -eq 1
check "the unit error of the Output list once" test "$(grep -c "error: unit 'kg' does not match" err.txt)" -eq 1
check "the missing x' once" test "$(grep -c "warning: 'x'' has no value" err.txt)" -eq 1
cd ..
exit $fail
