#!/bin/sh
# tier: slow
# tests/e2e/targets_runs.sh - several ODE statements and NAMEs with a directory (language.md 10.3)
# in NAME.m (GNU Octave) and NAME.py (/usr/bin/python3), 10.6's "the same model, the one the C
# program would run":
#   multi_ode.sh's scripts as one program named after the file: every run's tables agree with
#     the C program's (lib/tables_agree.sh: 1e-5 of each column's largest), in the same files
#     (correct/Data.1, wrong/deep/Data.1, below 'out' / --out DIR too); 'run' / --run performs
#     one; an override applies to every run and beats a later run's `Input :=` (x = 0.3 in both
#     runs, the closed forms x = 0.3 cos 2t and x = -0.25 + 0.55 cos 2t within 1e-6);
#   a missing value of a later run, and the run limit, refuse the program (exit 2, the message
#     of 10.5 for that run) before any run writes a file;
#   ODE() out/pend.m: the program is pend.m (named after the file), its table out/pend.1;
#   ODE statements that ask for different targets: the diagnostic at the later one, exit 1, no file;
#   a script whose stem is no identifier: the error of 10.6, and -o NAME.m instead;
#   an override of a quantity of a later run only (v = 0.5 m/s: x(1) = 0.5 + 0.5/e), the unit
#     after it read by every run;
#   the Python module's pieces per run: run1.rhs(t, run1.y0, run1.c0).
set -u
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/targets.sh"
has() { grep -qF -- "$2" "$1"; }
oct() {  # oct DIR EXPR: run EXPR in GNU Octave in DIR; its status is what EXPR returns
    (cd "$1" && octave --no-gui --norc --eval "exit($2)" >oct.out 2>oct.err)
}
agree() {  # agree WHAT REF OTHER: the tables agree
    r=$(sh "$top/tests/e2e/lib/tables_agree.sh" "$2" "$3") || { echo "FAIL $1: $r"; fail=1; return; }
    echo "ok   $1: $r"
}
row1() { sed -n 6p "$1" | awk '{print $2}'; }     # x at t = 0

# the spring and mass of multi_ode.sh; the second run pulls with F1 more and starts at 0.2 m
body='Constant k = 4 N/m, m = 1 kg, F1 = 1 N
Variable x'"''"'
Input x = 0.1 m, x'"'"' = 0 m/s, tFinal = 2 sec, tStep = 0.1 sec
Output t sec, x m, Force N'
soft='Force = -k*x
x'"''"' = Force/m'
hard='Force := -k*x - F1
x'"''"' := Force/m'
mkdir -p two && cd two || exit 1
printf '%s\n%s\nODE() soft\n%s\nInput x := 0.2 m\nODE() hard\n' "$body" "$soft" "$hard" > runs.mg
"$mgc" runs.mg 2>/dev/null && ./runs -q || { echo "FAIL: the C program of runs.mg"; exit 1; }
mkdir -p m py
"$mgc" -o runs.m runs.mg 2>err.txt; rc=$?
check "mgc -o runs.m of two ODE statements: exit 0" test $rc -eq 0 -a -s runs.m -a ! -s err.txt
"$mgc" -o runs.py runs.mg 2>err.txt; rc=$?
check "mgc -o runs.py of two ODE statements: exit 0" test $rc -eq 0 -a -s runs.py -a ! -s err.txt
check "runs.m is the function runs" test "$(head -1 runs.m)" = "function status = runs(varargin)"
check "  ... with each run's equations and their script lines" \
    sh -c "grep -qx '% runs.mg:5  Force = -k\*x' runs.m && grep -qx '% runs.mg:8  Force := -k\*x - F1' runs.m"
check "runs.py names each run's equations' lines too" \
    sh -c "grep -qx '    # runs.mg:5  Force = -k\*x' runs.py && grep -qx '    # runs.mg:8  Force := -k\*x - F1' runs.py"
cp runs.m m/ && cp runs.py py/
oct m "runs('quiet', true)"; rc=$?
check "Octave runs(): status 0 (got $rc)" test $rc -eq 0
(cd py && $py runs.py -q); rc=$?
check "python3 runs.py: exit 0 (got $rc)" test $rc -eq 0
for t in m py; do
    for k in soft.1 hard.1; do agree "$t/$k against the C program's" "$k" "$t/$k"; done
done
# one run; an override of every run, over the `Input x := 0.2 m` of run 2
rm -f m/soft.1 m/hard.1 py/soft.1 py/hard.1
oct m "runs('quiet', true, 'run', 'hard')"; rc=$?
check "Octave 'run', 'hard': status 0, hard.1 only" test $rc -eq 0 -a -s m/hard.1 -a ! -e m/soft.1
(cd py && $py runs.py -q --run hard); rc=$?
check "Python --run hard: exit 0, hard.1 only" test $rc -eq 0 -a -s py/hard.1 -a ! -e py/soft.1
oct m "runs('quiet', true, 'run', 'nope')"; rc=$?
check "Octave 'run', 'nope': status 2 and the runs listed" test $rc -eq 2
check "  ... the message" has m/oct.err "runs: error: 'run': there is no run 'nope'; the runs are soft, hard"
(cd py && $py runs.py -q --run nope 2>err); rc=$?
check "Python --run nope: exit 2, the C program's message" test $rc -eq 2 -a \
    "$(cat py/err)" = "runs: error: --run: there is no run 'nope'; the runs are soft, hard"
oct m "runs('quiet', true, 'x', 0.3)"
(cd py && $py runs.py -q --set x=0.3 m)
./runs -q --set x=0.3 --out c3
for t in m py; do
    check "$t: x = 0.3 replaces run 1's Input" test "$(row1 $t/soft.1)" = "3.000000E-01"
    check "$t: x = 0.3 replaces run 2's 'Input x := 0.2 m'" test "$(row1 $t/hard.1)" = "3.000000E-01"
    check "$t: run 1 at t = 1: x = 0.3 cos 2" awk 'NR == 16 { d = $2 - 0.3*cos(2); exit !(d < 1e-6 && d > -1e-6) }' $t/soft.1
    check "$t: run 2 at t = 1: x = -0.25 + 0.55 cos 2" \
        awk 'NR == 16 { d = $2 - (-0.25 + 0.55*cos(2)); exit !(d < 1e-6 && d > -1e-6) }' $t/hard.1
    agree "$t/hard.1 with x = 0.3 against the C program's" c3/hard.1 $t/hard.1
done
oct m "runs('quiet', true, 'zz', 1)"; rc=$?
check "Octave: a name no run has: status 2, the program's message" test $rc -eq 2
check "  ... the message" has m/oct.err "runs: error: 'zz' is not a constant, a state or an integration parameter of runs"
(cd py && $py runs.py -q --set zz=1 2>err); rc=$?
check "Python: --set of a name no run has: exit 2, the C program's message" test $rc -eq 2 -a \
    "$(cat py/err)" = "runs: error: --set: 'zz' is not a constant, a state or an integration parameter of runs"
# the module: each run's pieces
out=$(cd py && $py -c "import runs
d1 = runs.run1.rhs(0.0, runs.run1.y0, runs.run1.c0); d2 = runs.run2.rhs(0.0, runs.run2.y0, runs.run2.c0)
print('%.6g %.6g %s %s' % (d1[1], d2[1], runs.run2.NAME, runs.RUNS[0] is runs.run1))")
check "import runs: run1.rhs gives x'' = -4*0.1, run2.rhs -4*0.2 - 1 (got $out)" test "$out" = "-0.4 -1.8 hard True"
cd ..

# directories (below 'out' / --out), a missing value of run 3, the run limit
mkdir -p dirs && cd dirs || exit 1
cat > fourruns.mg <<'EOF2'
Constant k = 1 1/s^2, c
Variable x''
x'' = -k*x
Input x = 1 m, x' = 0 m/s, tFinal = 1 sec
ODE() correct/Data.m
Input x := 2 m
ODE() wrong/deep/Data.m
x'' := -k*x - c*x'
ODE() damped.m
Output x
EOF2
"$mgc" -o fr fourruns.mg 2>/dev/null && ./fr -q --set c=0.5 --out cres || { echo "FAIL: the C program of fourruns.mg"; exit 1; }
"$mgc" fourruns.mg 2>/dev/null; rc=$?
check "ODE() correct/Data.m ...: exit 0, fourruns.m named after the file" test $rc -eq 0 -a -s fourruns.m -a ! -e correct.m -a ! -e Data.m
"$mgc" -o fourruns.py fourruns.mg 2>/dev/null; rc=$?
check "-o fourruns.py: exit 0, fourruns.py" test $rc -eq 0 -a -s fourruns.py
mkdir -p m py && cp fourruns.m m/ && cp fourruns.py py/
oct m "fourruns('quiet', true)"; rc=$?
check "Octave, c missing in run 3: status 2" test $rc -eq 2
check "  ... the message of 10.5, for that run" has m/oct.err \
    "damped: error: no value for c (unknown unit); give each as a name-value argument in SI units ('NAME', VALUE)"
check "  ... and no run wrote a file" test ! -e m/correct -a ! -e m/wrong -a ! -e m/damped.1
(cd py && $py fourruns.py -q 2>err); rc=$?
check "Python, c missing in run 3: exit 2, the C program's message" test $rc -eq 2 -a \
    "$(cat py/err)" = "damped: error: no value for c (unknown unit); give each with --set NAME=VALUE [unit]"
check "  ... and no run wrote a file" test ! -e py/correct -a ! -e py/wrong -a ! -e py/damped.1
oct m "fourruns('quiet', true, 'c', 0.5, 'tStep', 1e-3, 'maxRows', 500)"; rc=$?
check "Octave, the run limit (1001 rows, 'maxRows', 500): status 2" test $rc -eq 2
check "  ... the message of 10.5 for run 1" has m/oct.err "correct/Data: error: tFinal and tStep give 1.001000E+03 rows; the limit is 500"
check "  ... and no run wrote a file" test ! -e m/correct -a ! -e m/wrong -a ! -e m/damped.1
(cd py && $py fourruns.py -q --set c=0.5 --set tStep=1e-3 --max-rows 500 2>err); rc=$?
check "Python, the run limit: exit 2, the message of 10.5 for run 1" test $rc -eq 2 -a \
    "$(cat py/err)" = "correct/Data: error: tFinal and tStep give 1.001000E+03 rows; the limit is 500 (raise it with --max-rows N)"
check "  ... and no run wrote a file" test ! -e py/correct -a ! -e py/wrong -a ! -e py/damped.1
oct m "fourruns('quiet', true, 'c', 0.5, 'out', 'res')"; rc=$?
check "Octave 'out', 'res': status 0 (got $rc)" test $rc -eq 0
(cd py && $py fourruns.py -q --set c=0.5 --out res); rc=$?
check "Python --out res: exit 0 (got $rc)" test $rc -eq 0
for t in m py; do
    for k in correct/Data.1 wrong/deep/Data.1 damped.1; do agree "$t/res/$k against the C program's" "cres/$k" "$t/res/$k"; done
    check "$t: the table's first line names the run" test "$(head -1 $t/res/wrong/deep/Data.1)" = "% FILE: wrong/deep/Data.1"
    check "$t: run 2 starts at x = 2" test "$(row1 $t/res/wrong/deep/Data.1)" = "2.000000E+00"
done
oct m "fourruns('quiet', true, 'c', 0.5)"
(cd py && $py fourruns.py -q --set c=0.5 --run wrong/deep/Data)
check "Octave without 'out': correct/Data.1, wrong/deep/Data.1, damped.1 in the directory" \
    test -s m/correct/Data.1 -a -s m/wrong/deep/Data.1 -a -s m/damped.1
check "Python --run wrong/deep/Data: that run's table only" test -s py/wrong/deep/Data.1 -a ! -e py/correct -a ! -e py/damped.1
cd ..

# one ODE statement whose NAME holds a directory: the program is named after the file
mkdir -p single && cd single || exit 1
printf "Variable x'\nx' = -x\nInput x = 1, tFinal = 1\nODE() out/pend.m\n" > pend.mg
"$mgc" pend.mg 2>err.txt; rc=$?
check "ODE() out/pend.m: exit 0, pend.m" test $rc -eq 0 -a -s pend.m -a ! -s err.txt
check "  ... the function pend" test "$(head -1 pend.m)" = "function status = pend(varargin)"
oct . "pend('quiet', true)"; rc=$?
check "  ... which writes out/pend.1 (status $rc)" test $rc -eq 0 -a -s out/pend.1
check "  ... x(1) = e^-1 within 1e-6" awk 'NR == 106 { d = $2 - exp(-1); exit !(d < 1e-6 && d > -1e-6) }' out/pend.1
sed 's/pend\.m/pend.py/' pend.mg > pend2.mg
"$mgc" pend2.mg 2>/dev/null && $py pend2.py -q; rc=$?
check "ODE() out/pend.py in pend2.mg: pend2.py writes out/pend.1 too" test $rc -eq 0 -a -s pend2.py
cp pend.mg my-pend.mg
"$mgc" my-pend.mg 2>err.txt; rc=$?
check "a script stem that is no identifier: exit 1" test $rc -eq 1 -a ! -e my-pend.m
check "  ... the error of 10.6 at the NAME" has err.txt "my-pend.mg:4:7: error: 'my-pend' cannot name a MATLAB function; use letters, digits and '_'"
"$mgc" -o mypend.m my-pend.mg 2>/dev/null; rc=$?
check "  ... -o mypend.m names it" test $rc -eq 0 -a -s mypend.m
cd ..

# a quantity of a later run only: the earlier run ignores its override (and the unit after it)
mkdir -p later && cd later || exit 1
cat > lv.mg <<'EOF2'
Constant k = 1 1/s
Variable x'
x' = -k*x
Input x = 1 m, tFinal = 1 s
ODE() a.py
Constant v = 0 m/s
x' := -k*x + v
ODE() b.py
EOF2
"$mgc" lv.mg 2>/dev/null && $py lv.py -q --set v=0.5 m/s; rc=$?
check "--set v=0.5 m/s, v a constant of run 2 only: exit 0 (got $rc)" test $rc -eq 0
check "  ... run 1: x(1) = e^-1 within 1e-6" awk 'NR == 106 { d = $2 - exp(-1); exit !(d < 1e-6 && d > -1e-6) }' a.1
check "  ... run 2: x(1) = 0.5 + 0.5 e^-1 within 1e-6" awk 'NR == 106 { d = $2 - (0.5 + 0.5*exp(-1)); exit !(d < 1e-6 && d > -1e-6) }' b.1
$py lv.py -q --set v=0.5 kg 2>err; rc=$?
check "--set v=0.5 kg: exit 2, the C program's message" test $rc -eq 2 -a \
    "$(cat err)" = "lv: error: --set v: unit 'kg' does not match the dimension of 'v' (m/s)"
sed 's/\.py$/.m/' lv.mg > lvm.mg && "$mgc" lvm.mg 2>/dev/null && rm -f a.1 b.1
oct . "lvm('quiet', true, 'v', 0.5)"; rc=$?
check "Octave 'v', 0.5: status 0, run 2: x(1) = 0.5 + 0.5 e^-1" \
    awk -v rc=$rc 'NR == 106 { d = $2 - (0.5 + 0.5*exp(-1)); exit !(rc == 0 && d < 1e-6 && d > -1e-6) }' b.1
cd ..

# ODE statements that ask for different targets
mkdir -p mixed && cd mixed || exit 1
printf "Variable x'\nx' = -x\nInput x = 1, tFinal = 1\nODE() a.m\nx' := -2*x\nODE() b.py\n" > mix.mg
"$mgc" mix.mg 2>err.txt; rc=$?
check "a.m then b.py: exit 1" test $rc -eq 1
check "  ... the diagnostic at the later one" has err.txt \
    "mix.mg:6:7: error: 'b.py' needs the target of the earlier runs (.m); write each target's runs in a script of its own"
check "  ... with the source line and caret" sh -c "sed -n 2p err.txt | grep -qx 'ODE() b.py' && sed -n 3p err.txt | grep -qx '      ^^^^'"
check "  ... and no file written" test "$(ls)" = "err.txt
mix.mg"
printf "Variable x'\nx' = -x\nInput x = 1, tFinal = 1\nODE() a\nODE() b.m\n" > mix2.mg
"$mgc" mix2.mg 2>err.txt; rc=$?
check "a (the C program) then b.m: exit 1, the diagnostic" test $rc -eq 1 -a ! -e mix2.m -a ! -e mix2
check "  ... names the C program" has err.txt "mix2.mg:5:7: error: 'b.m' needs the target of the earlier runs (C); write each target's runs in a script of its own"
# ODE() bmi then ODE() bmi.m and ODE() bmi.py (10.3): one run, three programs, the same table
printf "Variable x'\nx' = -2*x\nInput x = 1, tFinal = 1, tStep = 0.25\nOutput t, x\nODE() bmi\nODE() bmi.m\nODE() bmi.py\n" > bmi.mg
"$mgc" bmi.mg 2>err.txt; rc=$?
check "ODE() bmi, bmi.m, bmi.py: exit 0 (got $rc), no diagnostic, ./bmi, bmi.m and bmi.py" \
    test $rc -eq 0 -a ! -s err.txt -a -x bmi -a -s bmi.m -a -s bmi.py
./bmi -q --no-plot && mkdir -p c && mv bmi.1 c/
oct . "bmi('quiet', true, 'plot', false)" && mkdir -p m && mv bmi.1 m/
$py bmi.py -q --no-plot && mkdir -p p && mv bmi.1 p/
agree "bmi.m's table is ./bmi's" c/bmi.1 m/bmi.1
agree "bmi.py's table is ./bmi's" c/bmi.1 p/bmi.1
check "  ... x(1) = exp(-2)" awk 'NR > 5 && $1 == "1.000000E+00" { d = $2 - exp(-2); ok = d * d < 1e-12 } END { exit !ok }' c/bmi.1
"$mgc" -o mix.py mix.mg 2>/dev/null; rc=$?
check "-o mix.py chooses for every run: exit 0" test $rc -eq 0 -a -s mix.py
cd ..
exit $fail
