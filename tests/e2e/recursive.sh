#!/bin/sh
# tier: slow
# tests/e2e/recursive.sh - the recursive form of ODE(Kane, unknowns) and ODE(Lag, ...) (mgc --eom, mech/aba.c:
# the articulated-body algorithm as straight-line steps) against the dense form of the same
# equations (the mass matrix factored numerically), and against physics:
#   tree      a branched tree: body A turning about Nz> at No, B about A's x axis at A's tip, C
#             about A's y axis at its other end, a particle Q sliding along By>; full inertias,
#             gravity, a spring between Q and a point P of C (two branches), a damping torque
#             on B from A, a force at P: --check's recursive-vs-dense difference below 1e-12
#             with --eom=recursive (and the other methods below 1e-9), and the tables of
#             --eom=recursive and --eom=dense agree to 1e-7 over 2 s
#   relative  speeds of absolute angles for rigid links (w_B2 - w_B1 depends on the parent's
#             speed): not a tree of joints, so --eom=recursive warns and the dense form runs
#   chain     the 3-D chain of bench/ (n = 12): auto takes the recursive form above 5 speeds
#             (the C says so) and the dense one at n = 4; energy constant to 1e-6 (the table's 7 digits) over 2 s
#   suite     every Kane and Lagrange model of inputs/, tests/corpus/ and tests/scripts/ whose system is a
#             tree: mgc --check compares the recursive form with the dense one, below 1e-10
#   shared    the 3-D chain n = 20 in C: its bodies' steps in one function per shape (2 to 40
#             functions), warning-free, the same table as the one-function C of --split=0
#   frozen    Q.Translate(P, ...) then P.Translate again: Q's velocity stays the one formed at its
#             Translate (MotionGenesis's order), whether or not --echo made mgc form it at once
#   lagrange  ODE(Lag, ...) of GetDynamicsLagrange, with gravity as a force or in SystemPotential:
#             --check below 1e-12, U's table equal to Kane's, lazy at n = 16, K's check kept
#   lazy      Kane = System.GetDynamicsKane() read only by ODE: the equations are not formed,
#             and the C is the same as when --echo prints them (n = 16)
#   targets   the recursive form in NAME.m and NAME.py: Octave's and Python's tables agree with
#             the C program's to 1e-6 (when octave and /usr/bin/python3 with scipy are there)
set -u
. "$(dirname "$0")/lib/common.sh"
ok() { echo "ok   $1"; }
bad() { echo "FAIL $1"; fail=1; }
rows() { awk '!/^ *[-a-zA-Z(%]/ && NF > 1' "$1"; }
# the largest difference of two tables, relative to each column's largest magnitude
tables_diff() {
    rows "$1" >a.rows
    rows "$2" >b.rows
    awk 'NR == FNR { for (i = 1; i <= NF; i++) a[FNR, i] = $i; n = FNR; next }
         { if (FNR > n) { bad = 1; next }
           for (i = 1; i <= NF; i++) { d = a[FNR, i] - $i; if (d < 0) d = -d; if (d > dm[i]) dm[i] = d
               v = $i < 0 ? -$i : $i; if (v > vm[i]) vm[i] = v }
           m = FNR; nf = NF }
         END { if (bad || m != n || n == 0) { print "rows differ"; exit }
               w = 0; for (i = 1; i <= nf; i++) { r = dm[i] / (vm[i] > 1 ? vm[i] : 1); if (r > w) w = r }
               printf "%.3e\n", w }' a.rows b.rows
}
below() { awk -v d="$1" -v l="$2" 'BEGIN { exit !(d + 0 == d && d + 0 < l + 0) }'; }

# ---- tree -----------------------------------------------------------------------------
cat >tree.mg <<'EOF'
% a branched tree of three bodies and a particle
NewtonianFrame N
RigidBody A, B, C
Particle Q
Point P(C)
Constant LA = 0.6 m, LB = 0.4 m, LC = 0.5 m, g = 9.81 m/s^2, k = 40 N/m, Ln = 0.3 m
Constant b = 0.2 N*m*s/rad, F0 = 1.5 N
Variable qA'', qB'', qC'', s''
A.SetMass(mA = 2 kg)
B.SetMass(mB = 1 kg)
C.SetMass(mC = 1.5 kg)
Q.SetMass(mQ = 0.3 kg)
A.SetInertia(Acm, 0.04 kg*m^2, 0.06 kg*m^2, 0.07 kg*m^2, 0.01 kg*m^2, 0.005 kg*m^2, 0.002 kg*m^2)
B.SetInertia(Bcm, 0.02 kg*m^2, 0.01 kg*m^2, 0.025 kg*m^2, 0.003 kg*m^2, 0.001 kg*m^2, 0.002 kg*m^2)
C.SetInertia(Ccm, 0.03 kg*m^2, 0.035 kg*m^2, 0.02 kg*m^2, 0.004 kg*m^2, 0.002 kg*m^2, 0.001 kg*m^2)
A.RotateZ(N, qA)
B.RotateX(A, qB)
C.RotateY(A, qC)
Ao.Translate(No, 0>)
Acm.Translate(Ao, LA/2*Ax>)
Bo.Translate(Ao, LA*Ax>)
Bcm.Translate(Bo, LB/2*By>)
Co.Translate(Ao, -LA/3*Ax>)
Ccm.Translate(Co, -LC/2*Cz>)
P.Translate(Co, -LC*Cz>)
Q.Translate(Bo, s*By>)
System.AddForceGravity(-g*Nz>)
Q.AddForceSpring(P, k, Ln)
B.AddTorque(A, -b*qB'*Ax>)
P.AddForce(F0*Ny>)
Kane = System.GetDynamicsKane();
Input qA = 0.3 rad, qB = 0.5 rad, qC = -0.4 rad, s = 0.2 m, qA' = 1 rad/s, qB' = -0.5 rad/s, qC' = 0.2 rad/s, s' = 0
Input tFinal = 2 s, tStep = 0.01 s, absError = 1e-11, relError = 1e-11
Output t s, qA rad, qB rad, qC rad, s m
ODE(Kane, qA'', qB'', qC'', s'') tree
EOF
if "$mgc" --check --eom=recursive tree.mg >check.txt 2>&1; then
    r=$(sed -n 's/^check: the recursive form.*max relative difference \([^ ]*\) over.*/\1/p' check.txt)
    m=$(sed -n 's/^max relative difference: //p' check.txt)
    if [ -n "$r" ] && below "$r" 1e-12 && below "$m" 1e-9; then ok "tree: --check recursive vs dense $r, all methods $m"
    else bad "tree: --check"; cat check.txt; fi
else bad "tree: mgc --check failed"; cat check.txt; fi
mkdir -p rec dense
(cd rec && "$mgc" --eom=recursive ../tree.mg >mgc.txt 2>&1 && ./tree -q --no-plot) || { bad "tree: recursive build/run"; cat rec/mgc.txt; }
(cd dense && "$mgc" --eom=dense ../tree.mg >mgc.txt 2>&1 && ./tree -q --no-plot) || { bad "tree: dense build/run"; cat dense/mgc.txt; }
grep -q 'articulated-body algorithm over 4 bodies' rec/tree.c || bad "tree: the C of --eom=recursive does not say it is recursive"
if grep -q 'articulated-body' dense/tree.c; then bad "tree: --eom=dense wrote the recursive form"; fi
d=$(tables_diff rec/tree.1 dense/tree.1)
if below "$d" 1e-7; then ok "tree: tables of both forms agree to $d over 2 s"; else bad "tree: tables differ: $d"; fi

# ---- relative: not a tree of joints ---------------------------------------------------------
cat >relative.mg <<'EOF'
NewtonianFrame N
RigidBody B1, B2
Constant L = 1 m, g = 9.81 m/s^2
Variable q1'', q2''
B1.SetMassInertia(m = 1 kg, 0, 0, 0.1 kg*m^2)
B2.SetMassInertia(m, 0, 0, 0.1 kg*m^2)
B1.RotateZ(N, q1)
B2.RotateZ(N, q2)
B1o.Translate(No, 0>)
B1cm.Translate(B1o, -L/2*B1y>)
B2o.Translate(B1o, -L*B1y>)
B2cm.Translate(B2o, -L/2*B2y>)
System.AddForceGravity(-g*Ny>)
Kane = System.GetDynamicsKane()
Input q1 = 0.5 rad, q2 = 0.2 rad, tFinal = 1 s
Output t s, q1 rad, q2 rad
ODE(Kane, q1'', q2'') relative
EOF
if "$mgc" --check --eom=recursive relative.mg >check.txt 2>&1; then
    if grep -q "warning: no recursive form (--eom=recursive): the motion of 'B2' relative to 'B1' is not a joint of its own speeds; the dense form is used" check.txt &&
        ! grep -q 'check: the recursive form' check.txt && below "$(sed -n 's/^max relative difference: //p' check.txt)" 1e-9; then
        ok "relative: absolute angles of rigid links decline with the reason, the dense form checks"
    else bad "relative"; cat check.txt; fi
else bad "relative: mgc --check failed"; cat check.txt; fi

# ---- chain: auto by size, energy -------------------------------------------------------------
for n in 4 12; do
    sh "$top/bench/gen_chain.sh" chain3d $n >chain$n.mg
    "$mgc" --no-build chain$n.mg >/dev/null 2>&1 || bad "chain $n: mgc"
done
if grep -q 'articulated-body algorithm over 12 bodies' chain3d_12.c && ! grep -q articulated-body chain3d_4.c; then
    ok "chain: auto takes the recursive form at 12 speeds, the dense one at 4"
else bad "chain: auto's choice"; fi
# energy of the 12-link chain over 2 s (gravity only: KE + PE constant)
awk '/^Output/ { print "KE = System.GetKineticEnergy()"; print "PE = System.GetForceGravityPotentialEnergy(-g*Nz>, No)"
     print "Output t s, KE J, PE J"; print "Input tFinal = 2 s, tStep = 0.05 s, absError = 1e-10, relError = 1e-10"; next } { print }' chain12.mg >energy12.mg
if ! grep -q '^Output t s, KE J, PE J' energy12.mg; then
    # the generated chain has no Output line: add them before ODE
    awk '/^ODE/ { print "KE = System.GetKineticEnergy()"; print "PE = System.GetForceGravityPotentialEnergy(-g*Nz>, No)"
         print "Input tFinal = 2 s, tStep = 0.05 s, absError = 1e-10, relError = 1e-10"; print "Output t s, KE J, PE J" } { print }' chain12.mg >energy12.mg
fi
mkdir -p energy
if (cd energy && "$mgc" ../energy12.mg >mgc.txt 2>&1 && ./chain3d_12 -q --no-plot); then
    grep -q articulated-body energy/chain3d_12.c || bad "chain energy: not the recursive form"
    e=$(rows energy/chain3d_12.1 | awk 'NR == 1 { e0 = $2 + $3; s = ($2 > 0 ? $2 : -$2) + ($3 > 0 ? $3 : -$3) } { d = $2 + $3 - e0; if (d < 0) d = -d; if (d > m) m = d } END { printf "%.3e", m / (s > 1 ? s : 1) }')
    # KE + PE to the 7 digits of the table (PE is about 273 J)
    if below "$e" 1e-6; then ok "chain: 12 links, recursive form, energy constant to $e relative over 2 s"
    else bad "chain: energy drift $e"; fi
else bad "chain energy: build/run"; cat energy/mgc.txt; fi

# ---- shared: one function per shape of body -------------------------------------------------
sh "$top/bench/gen_chain.sh" chain3d 20 >chain20.mg
mkdir -p s1 s0
(cd s1 && "$mgc" ../chain20.mg >mgc.txt 2>&1 && ./chain3d_20 -q --no-plot --set tFinal=1) || { bad "shared: build/run"; cat s1/mgc.txt; }
(cd s0 && "$mgc" --split=0 ../chain20.mg >mgc.txt 2>&1 && ./chain3d_20 -q --no-plot --set tFinal=1) || { bad "shared: --split=0 build/run"; cat s0/mgc.txt; }
nf=$(grep -c '^static int model_seg[0-9]*(' s1/chain3d_20.c)
n0=$(grep -c '^static int model_seg[0-9]*(' s0/chain3d_20.c)
${CC:-cc} -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I"$top/runtime" -c -o s1/c.o s1/chain3d_20.c || bad "shared: warnings"
d=$(tables_diff s1/chain3d_20.1 s0/chain3d_20.1)
if [ "$nf" -ge 2 ] && [ "$nf" -le 40 ] && [ "$n0" = 0 ] && below "$d" 1e-9; then
    ok "shared: 20 bodies in $nf functions (one per shape), warning-free, table as one function's to $d"
else bad "shared: $nf functions (one function: $n0), tables $d"; fi

# ---- frozen: a velocity Translate left to form on demand is formed before a change --------------
cat >frozen.mg <<'EOF'
NewtonianFrame N
RigidFrame A
Particle P, Q
Variable q'', x''
Constant L = 1 m
P.SetMass(m = 1 kg)
Q.SetMass(m)
A.RotateZ(N, q)
P.Translate(No, x*Nx>)
Q.Translate(P, L*Ax>)
P.Translate(No, 2*x*Nx>)
v = Dot(Q.GetVelocity(N), Nx>)
x'' = 0
q'' = 0
Input x = 0 m, q = 0 rad, x' = 1 m/s, q' = 0 rad/s, tFinal = 0.1 s, tStep = 0.1 s
Output t s, v m/s
ODE() frozen
EOF
mkdir -p fz fze
(cd fz && "$mgc" ../frozen.mg >mgc.txt 2>&1 && ./frozen -q --no-plot) || bad "frozen: build/run"
(cd fze && "$mgc" --echo ../frozen.mg >mgc.txt 2>&1 && ./frozen -q --no-plot) || bad "frozen: --echo build/run"
v1=$(rows fz/frozen.1 | awk 'END { print $2 + 0 }'); v2=$(rows fze/frozen.1 | awk 'END { print $2 + 0 }')
if [ "$v1" = 1 ] && [ "$v2" = 1 ]; then
    ok "frozen: Q's velocity is the one of its Translate (x' = 1) after P is translated again, with and without --echo"
else bad "frozen: v = $v1 (without --echo), $v2 (with); 1 expected"; fi

# ---- suite: every Kane model that is a tree ---------------------------------------------------
# Solve(Kane, u1', ...) then ODE() NAME is also run as ODE(Kane, u1', ...) NAME, which is where
# the recursive form applies
nrec=0; nmod=0; names=""
for f in "$top"/inputs/*.mg "$top"/tests/corpus/*.mg "$top"/tests/scripts/*.mg; do
    grep -qi 'GetDynamicsKane\|GetDynamicsLagrange' "$f" || continue
    b=$(basename "$f" .mg)
    awk 'BEGIN { IGNORECASE = 1 }
         /^[A-Za-z_][A-Za-z0-9_]* *= *(System\.)?GetDynamics(Kane|Lagrange)\(/ { k = $1 }
         k != "" && match($0, "^Solve\\( *" k " *,") && !done { args = substr($0, RLENGTH + 1); sub(/\) *;? *$/, "", args); done = 1; next }
         /^ODE\(\)/ && args != "" { sub(/^ODE\(\)/, "ODE(" k ", " args ")"); print; next }
         { print }' "$f" >"suite_$b.mg"
    grep -q '^ODE(' "suite_$b.mg" || continue
    nmod=$((nmod + 1))
    (cd "$(dirname "$f")" && "$mgc" --check --eom=recursive "$OLDPWD/suite_$b.mg") >"suite_$b.txt" 2>&1
    r=$(sed -n 's/^check: the recursive form.*max relative difference \([^ ]*\) over.*/\1/p' "suite_$b.txt")
    for x in $r; do
        nrec=$((nrec + 1)); names="$names $b"
        below "$x" 1e-10 || { bad "suite: $b: recursive vs dense $x"; cat "suite_$b.txt"; }
    done
    m=$(sed -n 's/^max relative difference: \([0-9].*\)/\1/p' "suite_$b.txt")
    [ -z "$m" ] || below "$m" 1e-9 || { bad "suite: $b: --check $m"; cat "suite_$b.txt"; }
done
if [ $nrec -ge 7 ]; then ok "suite: the recursive forms of$names ($nrec of $nmod ODE(Kane or Lagrange, ...) models) agree with their dense forms below 1e-10"
else bad "suite: only $nrec recursive forms among $nmod ODE(Kane or Lagrange, ...) models"; fi

# ---- lagrange: ODE(Lag, ...) in the recursive form -----------------------------------------------
# the tree by Lagrange's method, with gravity as a force, and with gravity in SystemPotential = U
# only (its generalized forces -D(U, qj) enter the joints' equations): --check's recursive-vs-
# dense below 1e-12, and the table of U's recursive form equal to Kane's (rec/tree.1) to 1e-7
sed 's/^Kane = System.GetDynamicsKane();$/Lag = System.GetDynamicsLagrange()/; s/^ODE(Kane,/ODE(Lag,/' tree.mg >lag.mg
sed 's/^System.AddForceGravity(-g\*Nz>)$/U = System.GetForceGravityPotentialEnergy(-g*Nz>, No)/
     s/^Kane = System.GetDynamicsKane();$/Lag = System.GetDynamicsLagrange(SystemPotential = U)/; s/^ODE(Kane,/ODE(Lag,/' tree.mg >lagu.mg
grep -q '^U = ' lagu.mg && grep -q '^ODE(Lag,' lagu.mg || bad "lagrange: the scripts were not made"
for f in lag lagu; do
    "$mgc" --check --eom=recursive $f.mg >check_$f.txt 2>&1
    r=$(sed -n 's/^check: the recursive form.*max relative difference \([^ ]*\) over.*/\1/p' check_$f.txt)
    if [ -n "$r" ] && below "$r" 1e-12; then ok "lagrange: $f.mg --check recursive vs dense $r"
    else bad "lagrange: $f.mg --check"; cat check_$f.txt; fi
done
mkdir -p lu
if (cd lu && "$mgc" --eom=recursive ../lagu.mg >mgc.txt 2>&1 && ./tree -q --no-plot) && grep -q 'articulated-body' lu/tree.c; then
    d=$(tables_diff lu/tree.1 rec/tree.1)
    if below "$d" 1e-7; then ok "lagrange: SystemPotential = U in the recursive form, table equal to Kane's with gravity as a force to $d"
    else bad "lagrange: U's table differs from Kane's: $d"; fi
else bad "lagrange: lagu.mg build/run"; cat lu/mgc.txt; fi
# lazy: Lag read only by ODE, n = 16 with U: not formed, the same C as with --echo; and K that
# depends on a variable that is no coordinate is still the error of 7.3 though K is not formed
sh "$top/bench/gen_chain.sh" chain3d 16 |
    sed 's/^System.AddForceGravity( -g\*Nz> )$/U = System.GetForceGravityPotentialEnergy(-g*Nz>, No)/
         s/^Kane = System.GetDynamicsKane()$/Lag = System.GetDynamicsLagrange(SystemPotential = U)/; s/^ODE( *Kane,/ODE(Lag,/' >lazyl.mg
mkdir -p ll1 ll2
(cd ll1 && "$mgc" --no-build ../lazyl.mg) >/dev/null 2>&1 || bad "lagrange lazy: mgc"
(cd ll2 && "$mgc" --no-build --echo ../lazyl.mg) >ll2/echo.txt 2>&1 || bad "lagrange lazy: mgc --echo"
if grep -q 'articulated-body algorithm over 16 bodies' ll1/chain3d_16.c && cmp -s ll1/chain3d_16.c ll2/chain3d_16.c &&
   grep -q '^-> (.*) Lag\[16\] = ' ll2/echo.txt; then
    ok "lagrange lazy: n = 16 by auto in the recursive form, the same C whether the equations are formed (--echo) or not"
else bad "lagrange lazy: not recursive, or the C differs, or --echo did not print Lag[16]"; fi
awk '/^U = /{ print "Variable w'"''"'"; print "Constant kw = 1 1/s^2"; print "w'"''"' = -kw*w"; print "Particle Q"
              print "Q.SetMass(mQ = 0.1 kg)"; print "Q.Translate(B16o, w*B16x>)" } { print }' lazyl.mg >lazyw.mg
"$mgc" --no-build lazyw.mg >/dev/null 2>lazyw.err
if [ $? -eq 1 ] && grep -q "error: kinetic energy depends on 'w', which is not a generalized coordinate" lazyw.err; then
    ok "lagrange lazy: K with a variable that is no coordinate is still an error"
else bad "lagrange lazy: no error for K with w"; cat lazyw.err; fi

# ---- lazy: the equations are not formed when only ODE reads them --------------------------------
sh "$top/bench/gen_chain.sh" chain3d 16 >lazy.mg
sed 's/^Kane = System.GetDynamicsKane()$/Kane = System.GetDynamicsKane();/' lazy.mg >lazy2.mg
mkdir -p l1 l2
(cd l1 && "$mgc" --no-build --eom=recursive ../lazy.mg) >/dev/null 2>&1 || bad "lazy: mgc"
# the same model whose equations are printed (--echo): formed, and the same C
(cd l2 && "$mgc" --no-build --eom=recursive --echo ../lazy.mg) >l2/echo.txt 2>&1 || bad "lazy: mgc --echo"
if cmp -s l1/chain3d_16.c l2/chain3d_16.c && grep -q '^-> (.*) Kane\[16\] = ' l2/echo.txt; then
    ok "lazy: the C is the same whether the equations are formed (--echo prints them) or not"
else bad "lazy: the C differs, or --echo did not print Kane[16]"; fi

# ---- targets: NAME.m and NAME.py in the recursive form -----------------------------------------
sed 's/^ODE(Kane, qA.., qB.., qC.., s..) tree$/ODE(Kane, qA'"''"', qB'"''"', qC'"''"', s'"''"') tree.m/' tree.mg >treem.mg
sed 's/^ODE(Kane, qA.., qB.., qC.., s..) tree$/ODE(Kane, qA'"''"', qB'"''"', qC'"''"', s'"''"') tree.py/' tree.mg >treep.mg
mkdir -p tm tp
if command -v octave >/dev/null 2>&1; then
    if (cd tm && "$mgc" --eom=recursive ../treem.mg && grep -q 'articulated-body' tree.m &&
        octave --no-gui --norc --eval "exit(tree('quiet', true, 'plot', false))" >oct.txt 2>&1); then
        d=$(tables_diff tm/tree.1 rec/tree.1)
        if below "$d" 1e-6; then ok "targets: Octave's table of the recursive form agrees with C's to $d"
        else bad "targets: Octave's table differs: $d"; fi
    else bad "targets: NAME.m"; cat tm/oct.txt 2>/dev/null | tail -5; fi
else echo "skip targets: no octave"; fi
if /usr/bin/python3 -c 'import numpy, scipy' 2>/dev/null; then
    if (cd tp && "$mgc" --eom=recursive ../treep.mg && grep -q 'articulated-body' tree.py &&
        /usr/bin/python3 tree.py -q --no-plot >py.txt 2>&1); then
        d=$(tables_diff tp/tree.1 rec/tree.1)
        if below "$d" 1e-6; then ok "targets: Python's table of the recursive form agrees with C's to $d"
        else bad "targets: Python's table differs: $d"; fi
    else bad "targets: NAME.py"; cat tp/py.txt 2>/dev/null | tail -5; fi
else echo "skip targets: no python3 with scipy"; fi

exit $fail
