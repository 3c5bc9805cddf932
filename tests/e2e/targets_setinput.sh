#!/bin/sh
# tier: slow
# tests/e2e/targets_setinput.sh - SolveSetInput (language.md 10.7) in NAME.m (GNU Octave) and
# NAME.py (/usr/bin/python3), as in the C program:
#   inputs/fourbar.mg cut to its first ODE statement (ODE(...) fourbar, fourbar.m, fourbar.py):
#     the tables agree with the C program's (lib/tables_agree.sh, 1e-5 of each column's largest),
#     and row 1 (the solved angles, the loop residual) is the C program's as printed;
#   a link length changed ('LB', 0.36 / --set LB=0.36 m): new angles, the C's with the same --set;
#   a listed name changed (qB): only the guess; still solved, to the same angles;
#   a loop that cannot close (LB = 1 m): the C program's message of 10.7, exit 1, no table;
#   inputs/fourbar.mg itself (two runs): each run's row 1 is the C's, and LB = 1 m stops it as in C;
#   a constant as the unknown (a pendulum's length L = h / cos(q)), with an expression constant
#     of it and an EvaluateToNumber Input of that (7.7: computed after the solve): the closed form;
#   the equation-count and name checks are mgc's, the same for every target.
set -u
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/targets.sh"
oct() {  # oct DIR EXPR: run EXPR in GNU Octave in DIR; its status is what EXPR returns
    (cd "$1" && octave --no-gui --norc --eval "exit($2)" >out 2>err)
}
row1() { sed -n 6p "$1"; }                  # the first row of a table
# the SolveSetInput line of a program's standard error
siline() { grep "SolveSetInput" "$1"; }

# ---- the four-bar, one ODE statement, in each target ----
sed -n '1,/^ODE( Zero, qB'"''"', qC'"''"' )  correct\/fourbar$/p' "$top/inputs/fourbar.mg" >base.mg
check "base.mg: inputs/fourbar.mg up to its first ODE statement" grep -q "^ODE( Zero, qB'', qC'' )  correct/fourbar$" base.mg
for t in c m py; do
    mkdir -p $t
    case $t in c) ext="" ;; *) ext=".$t" ;; esac
    sed "s|^ODE( Zero, qB'', qC'' )  correct/fourbar$|ODE( Zero, qB'', qC'' )  fourbar$ext|" base.mg >$t/fourbar.mg
    (cd $t && "$mgc" fourbar.mg >/dev/null 2>mgc.err)
    check "ODE(...) fourbar$ext: mgc compiles it without a diagnostic" test $? -eq 0 -a ! -s $t/mgc.err
done
check "fourbar.m has mdlSetInput with the loop equations and the script line" \
    sh -c "grep -q '^function \[mg_f, mg_J, mg_mag\] = mdlSetInput(u, VAR)$' m/fourbar.m &&
           grep -qF \"% fourbar.mg:26  SolveSetInput( [Loop; Dt(Loop)], qB = 30 deg\" m/fourbar.m &&
           grep -qF 'mg_f(1) = mg_t1 + mg_t2 + mg_t3 + mg_t4;' m/fourbar.m"
check "fourbar.py has setinput(c, y) with the loop equations and the script line" \
    sh -c "grep -q '^def setinput(c, y):$' py/fourbar.py &&
           grep -qF \"# fourbar.mg:26  SolveSetInput( [Loop; Dt(Loop)], qB = 30 deg\" py/fourbar.py &&
           grep -qF 'mg_f[0] = mg_t1 + mg_t2 + mg_t3 + mg_t4' py/fourbar.py"
check "neither needs mgc at run time" sh -c "! grep -q mgc_ m/fourbar.m py/fourbar.py"
(cd c && ./fourbar -q >/dev/null 2>err && mkdir -p tight &&
    ./fourbar -q --out tight --set relError=1e-15 --set absError=1e-15 >/dev/null 2>&1)
check "C: ./fourbar runs" test -s c/fourbar.1 -a -s c/tight/fourbar.1
oct m "fourbar('quiet', true, 'plot', false)"; check "Octave: fourbar() exits 0" test $? -eq 0
(cd py && $py fourbar.py -q --no-plot >out 2>err); check "Python: python3 fourbar.py exits 0" test $? -eq 0
for t in m py; do
    r=$(sh "$top/tests/e2e/lib/tables_agree.sh" c/fourbar.1 $t/fourbar.1 c/tight/fourbar.1 1e-12)
    check "$t: the table agrees with the C program's: $r" test $? -eq 0
    check "$t: row 1, the solved angles, is the C program's as printed ($(row1 c/fourbar.1 | awk '{ print "qB = " $3 ", qC = " $4 " deg" }'))" \
        test "$(row1 $t/fourbar.1)" = "$(row1 c/fourbar.1)"
done
qB=$(row1 c/fourbar.1 | awk '{ print $3 }')
(cd py && $py -c "import fourbar, math; print('%.6E' % (fourbar.y0[1] * 180 / math.pi))" >imp 2>&1)
check "Python: import fourbar; y0 has the solved qB ($(cat py/imp) deg, the C's $qB)" test "$(cat py/imp)" = "$qB"

# ---- a link length: new angles; a listed name: only the guess ----
(cd c && ./fourbar -q --out lb --set "LB=0.36 m" >/dev/null 2>&1 && ./fourbar -q --out qb --set "qB=10 deg" >/dev/null 2>&1)
oct m "fourbar('LB', 0.36, 'quiet', true, 'plot', false)" && mkdir -p m/lb && mv m/fourbar.1 m/lb/
oct m "fourbar('qB', 10*pi/180, 'quiet', true, 'plot', false)" && mkdir -p m/qb && mv m/fourbar.1 m/qb/
(cd py && $py fourbar.py -q --no-plot --out lb --set "LB=0.36 m" && $py fourbar.py -q --no-plot --out qb --set "qB=10 deg")
lb=$(row1 c/lb/fourbar.1 | awk '{ print $3 }')
check "C, --set LB=0.36 m: other angles (qB = $lb deg, not $qB)" test -n "$lb" -a "$lb" != "$qB"
check "C, --set qB=10 deg: the same angles (qB = $(row1 c/qb/fourbar.1 | awk '{ print $3 }'))" \
    test "$(row1 c/qb/fourbar.1 | awk '{ print $2, $3, $4 }')" = "$(row1 c/fourbar.1 | awk '{ print $2, $3, $4 }')"
for t in m py; do
    check "$t: LB = 0.36 m gives the C program's row 1 ($(row1 $t/lb/fourbar.1 | awk '{ print "qB = " $3 ", qC = " $4 }'))" \
        test "$(row1 $t/lb/fourbar.1)" = "$(row1 c/lb/fourbar.1)"
    check "$t: qB = 10 deg, a guess: still solved, the angles as without it, row 1 the C's with it" \
        test "$(row1 $t/qb/fourbar.1 | awk '{ print $2, $3, $4 }')" = "$(row1 c/fourbar.1 | awk '{ print $2, $3, $4 }')" \
             -a "$(row1 $t/qb/fourbar.1)" = "$(row1 c/qb/fourbar.1)"
done

# ---- a loop that cannot close: the message of 10.7, exit 1, nothing written ----
rm -f c/fourbar.1 m/fourbar.1 py/fourbar.1
(cd c && ./fourbar -q --set "LB=1 m" >/dev/null 2>err1); rc=$?
msg=$(siline c/err1)
check "C, --set LB=1 m: exit 1 (got $rc) and the message of 10.7" \
    sh -c "test $rc -eq 1 && echo \"\$1\" | grep -Eqx \"fourbar: error: SolveSetInput did not converge: residual [0-9.]+E[-+][0-9]+ after 100 iterations \\(qB = [-0-9.e]+, qC = [-0-9.e]+, qB' = [-0-9.e]+, qC' = [-0-9.e]+\\)\"" sh "$msg"
echo "C: $msg"
oct m "fourbar('LB', 1, 'quiet', true, 'plot', false)"; rc=$?
check "Octave, 'LB', 1: exit 1 (got $rc), the C program's message, no table" \
    sh -c "test $rc -eq 1 && test \"\$(grep SolveSetInput m/err)\" = \"\$1\" && test ! -e m/fourbar.1" sh "$msg"
(cd py && $py fourbar.py -q --no-plot --set "LB=1 m" >out 2>err1); rc=$?
check "Python, --set LB=1 m: exit 1 (got $rc), the C program's message, no table" \
    sh -c "test $rc -eq 1 && test \"\$(grep SolveSetInput py/err1)\" = \"\$1\" && test ! -e py/fourbar.1" sh "$msg"
(cd py && $py fourbar.py -q --no-plot --out far --set "LB=1 m" >out 2>&1)
check "Python, --out far: not even the directory is made" test ! -e py/far

# ---- inputs/fourbar.mg itself: two runs, each solved at its start (the second after its Input b :=) ----
mkdir -p full/m full/py && cd full || exit 1
"$mgc" "$top/inputs/fourbar.mg" >/dev/null 2>&1 && "$mgc" -o fourbar.m "$top/inputs/fourbar.mg" 2>m.err &&
    "$mgc" -o fourbar.py "$top/inputs/fourbar.mg" 2>py.err
check "inputs/fourbar.mg: mgc writes fourbar.m and fourbar.py" test $? -eq 0 -a ! -s m.err -a ! -s py.err
cp fourbar.m m/ && cp fourbar.py py/
./fourbar -q >/dev/null 2>&1
oct m "fourbar('quiet', true, 'plot', false)"
(cd py && $py fourbar.py -q --no-plot >out 2>err)
for t in m py; do
    for run in correct perturbed; do
        check "$t: $run/fourbar.1 row 1 is the C program's ($(row1 $run/fourbar.1 | awk '{ print "qB = " $3 ", qC = " $4 ", Loop[1] = " $5 }'))" \
            test -n "$(row1 $run/fourbar.1)" -a "$(row1 $t/$run/fourbar.1)" = "$(row1 $run/fourbar.1)"
    done
done
rm -rf correct perturbed m/correct m/perturbed py/correct py/perturbed
./fourbar -q --set "LB=1 m" >/dev/null 2>err1
msg=$(siline err1)
check "C, --set LB=1 m: run 1's message of 10.7 and nothing written ($msg)" \
    sh -c "echo \"\$1\" | grep -q '^correct/fourbar: error: SolveSetInput did not converge: ' && test ! -e correct -a ! -e perturbed" sh "$msg"
oct m "fourbar('LB', 1, 'quiet', true, 'plot', false)"; rc=$?
check "Octave, 'LB', 1: exit 1 (got $rc), the C program's message, nothing written" \
    sh -c "test $rc -eq 1 && test \"\$(grep SolveSetInput m/err)\" = \"\$1\" && test ! -e m/correct -a ! -e m/perturbed" sh "$msg"
(cd py && $py fourbar.py -q --no-plot --set "LB=1 m" >out 2>err1); rc=$?
check "Python, --set LB=1 m: exit 1 (got $rc), the C program's message, nothing written" \
    sh -c "test $rc -eq 1 && test \"\$(grep SolveSetInput py/err1)\" = \"\$1\" && test ! -e py/correct -a ! -e py/perturbed" sh "$msg"
cd ..

# ---- a constant as the unknown, before the EvaluateToNumber Inputs ----
mkdir -p len && cd len || exit 1
cat > lenp.mg <<'MG'
% a pendulum whose length L is solved so that its bob hangs h below the pivot at q = 30 deg
Constant  g = 9.81 m/s^2, h = 0.8 m, L
Constant  w = sqrt( g/L )
Variable  q''
q'' = -w^2*sin( q )
SolveSetInput( L*cos(q) - h, L = 1 m )
Input     q = 30 deg, q' = EvaluateToNumber( 0.1*w )
Input     tFinal = 1 sec, tStep = 0.1 sec, absError = 1.0E-10, relError = 1.0E-10
Output    t sec, q deg, q' rad/s, L m, w 1/s
ODE()     lenp
MG
mkdir -p m py
"$mgc" lenp.mg && "$mgc" -o lenp.m lenp.mg && "$mgc" -o lenp.py lenp.mg || { echo "FAIL mgc lenp"; exit 1; }
mv lenp.m m/ && mv lenp.py py/
./lenp -q >/dev/null
oct m "lenp('quiet', true, 'plot', false)"
(cd py && $py lenp.py -q --no-plot)
# L = h / cos(30 deg) = 0.9237604307 m, w = sqrt(g/L), q' = 0.1 w at t = 0
for t in . m py; do
    case $t in .) label=C ;; m) label=Octave ;; *) label=Python ;; esac
    check "$label: L = h / cos(30 deg), w = sqrt(g / L) and q' = 0.1 w at t = 0 ($(row1 $t/lenp.1))" \
        awk 'NR == 6 { L = 0.8 / cos(atan2(1, 1) / 1.5); w = sqrt(9.81 / L)
                      exit !(($4 - L)^2 < 1e-12 && ($5 - w)^2 < 1e-10 && ($3 - 0.1 * w)^2 < 1e-12) }' $t/lenp.1
done
for t in m py; do
    r=$(sh "$top/tests/e2e/lib/tables_agree.sh" lenp.1 $t/lenp.1)
    check "$t: lenp's table agrees with the C program's: $r" test $? -eq 0
done
cd ..

# ---- the checks are mgc's, the same for every target ----
for ext in "" .m .py; do
    cat > bad$ext.mg <<MG
Constant L = 1 m, k
Variable x'', y''
x'' = -x
y'' = -y
Eq[1] = x^2 + y^2 - L^2
Eq[2] = x - y
SolveSetInput( Eq, x = 1 m, y = 0 m, k = 2 )
SolveSetInput( Eq, x'' = 1, y = 0 )
Input tFinal = 1 s
ODE() bad$ext
MG
    "$mgc" bad$ext.mg >/dev/null 2>bad$ext.err; rc=$?
    check "ODE() bad$ext: exit 1 (got $rc), no file" test $rc -eq 1 -a ! -e bad$ext -a ! -e bad.c
    check "  ... 2 equations, 3 unknowns" grep -qF "bad$ext.mg:7:1: error: SolveSetInput expects as many equations as unknowns: 2 equations, 3 unknowns" bad$ext.err
    check "  ... x'' is not a state" grep -qF "bad$ext.mg:8:20: error: 'x''' cannot be solved by SolveSetInput: it is not a state or a constant that takes an Input value" bad$ext.err
done
exit $fail
