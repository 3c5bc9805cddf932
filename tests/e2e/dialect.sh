#!/bin/sh
# tests/e2e/dialect.sh - the dialect is chosen by content, not by the `.al` extension (language.md
# 12): MotionGenesis users kept `.al` for MotionGenesis scripts, so a file is read as MotionGenesis
# unless --dialect=autolev is given or the first statement that only one dialect has is an Autolev
# 4.1 one (FRAMES, BODIES, MOTIONVARIABLES, AUTOZ, SIMPROT(...), KANE(), FR(), ...); `Newtonian N`
# and the plurals decide nothing, NewtonianFrame or an X.Cmd(...) call decides for MotionGenesis.
# An Autolev file gives one error at that statement; an Autolev statement further down a
# MotionGenesis file is an unknown statement with the hint `(an Autolev 4.1 statement)`.
set -u
. "$(dirname "$0")/lib/common.sh"

# a MotionGenesis script named .al, as MGView's course samples are: compiled and run
cat > spin.al <<'EOF'
% a MotionGenesis script in a .al file
NewtonianFrame N
RigidBody      B
Variable       q'
Constant       w = 2 rad/s
B.RotateZ( N, q )
q' = w
Input          q = 0 deg, tFinal = 1 s, tStep = 0.5 s
Output         t s, q rad
ODE()          spin
EOF
"$mgc" spin.al 2>err.txt; rc=$?
check "spin.al (NewtonianFrame, B.RotateZ): read as MotionGenesis, exit 0 (got $rc), no diagnostic" test $rc -eq 0 -a ! -s err.txt
./spin -q --no-plot 2>/dev/null
check "  ... ./spin runs: q(1) = 2 rad" test "$(awk 'NR > 5 && $1 == "1.000000E+00" { print $2 }' spin.1)" = "2.000000E+00"

# an Autolev file named .txt: one error, at its first Autolev-only statement (Newtonian N and
# CONSTANTS, valid in both, and the comment decide nothing)
cat > pend.txt <<'EOF'
% FRAMES in a comment decides nothing
NEWTONIAN N
CONSTANTS L, G
   FRAMES A
SIMPROT(N, A, 3, Q)
EOF
"$mgc" pend.txt 2>err.txt; rc=$?
check "pend.txt (NEWTONIAN, CONSTANTS, FRAMES): exit 1 (got $rc)" test $rc -eq 1
check "  ... pend.txt:4:4: error: the Autolev dialect is not supported by this version of mgc" \
    test "$(head -1 err.txt)" = "pend.txt:4:4: error: the Autolev dialect is not supported by this version of mgc"
check "  ... one diagnostic (its source line and caret)" test "$(grep -c 'error:' err.txt)" = 1 -a "$(sed -n 3p err.txt)" = "   ^^^^^^"
# a call decides: SIMPROT( after `x = 1; `, FR() in an assignment
printf 'Newtonian N\nx = 1; SIMPROT(N, A, 3, Q)\n' > call.al
"$mgc" call.al 2>err.txt
check "x = 1; SIMPROT(...): the Autolev error at SIMPROT (2:8)" \
    test "$(head -1 err.txt)" = "call.al:2:8: error: the Autolev dialect is not supported by this version of mgc"
printf 'Variables Q\x27\nZero = FR() + FRSTAR()\n' > kane.al
"$mgc" kane.al 2>err.txt
check "Zero = FR() + FRSTAR(): the Autolev error at FR (2:8)" \
    test "$(head -1 err.txt)" = "kane.al:2:8: error: the Autolev dialect is not supported by this version of mgc"
# a MotionGenesis method call first: MotionGenesis, and the Autolev statements below are unknown
cat > mixed.al <<'EOF'
Newtonian      N
Particle       P
P.SetMass( 1 kg )
FRAMES A
x = KANE()
EOF
"$mgc" --check mixed.al 2>err.txt; rc=$?
check "P.SetMass( 1 kg ) first: read as MotionGenesis, exit 1 (got $rc)" test $rc -eq 1
check "  ... mixed.al:4:1: error: unknown statement 'FRAMES' (an Autolev 4.1 statement)" \
    grep -qx "mixed.al:4:1: error: unknown statement 'FRAMES' (an Autolev 4.1 statement)" err.txt
check "  ... mixed.al:5:5: error: 'KANE' is not a function (an Autolev 4.1 statement)" \
    grep -qx "mixed.al:5:5: error: 'KANE' is not a function (an Autolev 4.1 statement)" err.txt
check "  ... no Autolev dialect error" sh -c '! grep -q "Autolev dialect" err.txt'
# Frames as a name (not a statement of words) decides nothing
printf 'Frames = 3\nVariable x\047\nx\047 = -Frames*x\nInput x = 1, tFinal = 1 s\nODE() fr\n' > name.al
"$mgc" --check name.al 2>err.txt; rc=$?
check "Frames = 3: a quantity, read as MotionGenesis (exit $rc)" test $rc -eq 0 -a ! -s err.txt
# --dialect
"$mgc" --dialect=autolev spin.al 2>err.txt; rc=$?
check "--dialect=autolev spin.al: exit 1 (got $rc), the Autolev error" \
    sh -c "test $rc -eq 1 && grep -q '^spin.al:1:1: error: the Autolev dialect is not supported by this version of mgc$' err.txt"
"$mgc" --check --dialect=motiongenesis pend.txt 2>err.txt; rc=$?
check "--dialect=motiongenesis pend.txt: read as MotionGenesis, FRAMES unknown with the hint" \
    sh -c "test $rc -eq 1 && grep -q \"^pend.txt:4:4: error: unknown statement 'FRAMES' (an Autolev 4.1 statement)$\" err.txt && ! grep -q 'Autolev dialect' err.txt"
"$mgc" --dialect=fortran spin.al 2>err.txt; rc=$?
check "--dialect=fortran: exit 2 (got $rc), an unknown option" test $rc -eq 2
exit $fail
