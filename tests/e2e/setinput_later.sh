#!/bin/sh
# tests/e2e/setinput_later.sh - SolveSetInput and a later `Input x := ...` (language.md 10.7), in
# the C program.  The four-bar of 10.7 (La = 1 m, Lb = Lc = 2 m, Ln = 1 m along Ny>, qA = 30 deg)
# from the guesses qB = 30 deg, qC = 35 deg closes at qB = 74.47751 deg, qC = 45.52249 deg (the
# assembly nearest the guesses, 60 deg +- asin(1/4)).  Then, as MotionGenesis's own four-bar sample
# does to show constraint stabilization, `Input qB := 90 deg` after that ODE statement ends the
# solve for the later run: it starts at qB = 90 deg as given, qC keeping the value the last solve
# gave it (45.52249 deg), with the loop open; `--run wrong/Data` alone does that solve too; a
# --set of a listed name gives that run's start value; an Input := before the first ODE after
# the SolveSetInput replaces the guess (still solved); an Input of another name does not end the
# solve; a SolveSetInput after the Input := solves again for the runs after it.
set -u
. "$(dirname "$0")/lib/common.sh"
row1() { sed -n 6p "$1" | awk '{ printf "%.5f %.5f", $2, $3 }'; }          # qB, qC at t = 0 (deg)
loop() { sed -n 6p "$1" | awk '{ print ($4 * $4 + $5 * $5 < 1e-20) ? "closed" : "open" }'; }

head='NewtonianFrame N
RigidFrame     A, B, C                       % crank, coupler, rocker, each rotated about Nz> from N
Constant       La = 1 m, Lb = 2 m, Lc = 2 m, Ln = 1 m
Variable       qA'"'"', qB'"'"', qC'"'"'
A.RotateZ( N, qA );   B.RotateZ( N, qB );   C.RotateZ( N, qC )
loop> = La*Ax> + Lb*Bx> - Lc*Cx> - Ln*Ny>    % the ground link Ln along Ny> from A'"'"'s pivot
Loop[1] = Dot( loop>, Nx> )
Loop[2] = Dot( loop>, Ny> )
qA'"'"' = 0;   qB'"'"' = 0;   qC'"'"' = 0                % held still: only the start values matter
SolveSetInput( Loop, qB = 30 deg, qC = 35 deg )
Input          qA = 30 deg
Input          tFinal = 1 sec, tStep = 1 sec
Output         t sec, qB deg, qC deg, Loop[1] m, Loop[2] m'

printf '%s\nODE()          correct/Data\nInput          qB := 90 deg\nODE()          wrong/Data\n' "$head" > fourbar.mg
"$mgc" fourbar.mg 2>err.txt; rc=$?
check "fourbar.mg (two runs, Input qB := 90 deg between): exit 0 (got $rc), no diagnostic" test $rc -eq 0 -a ! -s err.txt
./fourbar -q 2>err.txt
check "  ... ./fourbar performs both runs" test -s correct/Data.1 -a -s wrong/Data.1 -a ! -s err.txt
check "  ... correct/Data: qB = 74.47751 deg, qC = 45.52249 deg (got $(row1 correct/Data.1)), the loop closed" \
    test "$(row1 correct/Data.1)" = "74.47751 45.52249" -a "$(loop correct/Data.1)" = closed
check "  ... wrong/Data starts at qB = 90 deg as given, qC = 45.52249 deg (got $(row1 wrong/Data.1)), the loop open" \
    test "$(row1 wrong/Data.1)" = "90.00000 45.52249" -a "$(loop wrong/Data.1)" = open
./fourbar -q --run wrong/Data --out alone
check "--run wrong/Data alone: the same start ($(row1 alone/wrong/Data.1)), correct/Data not performed" \
    test "$(row1 alone/wrong/Data.1)" = "90.00000 45.52249" -a ! -e alone/correct
./fourbar -q --run wrong/Data --out s80 --set "qB=80 deg"
check "--set qB=80 deg: wrong/Data starts at 80 deg (got $(row1 s80/wrong/Data.1))" \
    test "$(row1 s80/wrong/Data.1)" = "80.00000 45.52249"
./fourbar -q --out s20 --set "qC=20 deg"
check "--set qC=20 deg: a guess for correct/Data (still 74.47751, 45.52249: $(row1 s20/correct/Data.1)), wrong/Data's start (90, 20: $(row1 s20/wrong/Data.1))" \
    test "$(row1 s20/correct/Data.1)" = "74.47751 45.52249" -a "$(row1 s20/wrong/Data.1)" = "90.00000 20.00000"
grep -q 'setinput_keep\[\] = {1, 0}' fourbar.c
check "  ... fourbar.c: qB re-set, qC kept from the solve" test $? -eq 0

# an Input := before the first ODE after the SolveSetInput replaces the guess: still solved
# (guesses near the crossed assembly give the crossed one, 240 deg -+ asin(1/4) less 360)
printf '%s\nInput          qB := -130 deg, qC := -100 deg\nODE()          guess\n' "$head" > guess.mg
"$mgc" guess.mg 2>/dev/null && ./guess -q
check "Input qB := -130 deg, qC := -100 deg before the ODE: new guesses, the crossed assembly (got $(row1 guess.1))" \
    test "$(row1 guess.1)" = "-134.47750 -105.52250" -a "$(loop guess.1)" = closed
# an Input of a name the statement does not list does not end the solve
printf '%s\nODE()          a/Data\nInput          Ln := 1.5 m\nODE()          b/Data\n' "$head" > other.mg
"$mgc" other.mg 2>/dev/null && ./other -q
check "Input Ln := 1.5 m between: b/Data solved again, the loop closed for the new ground link ($(row1 b/Data.1))" \
    test "$(loop b/Data.1)" = closed -a "$(row1 b/Data.1)" != "$(row1 a/Data.1)"
# a SolveSetInput after the Input := solves again for the runs after it
printf '%s\nODE()          a/Data\nInput          qB := 90 deg\nODE()          b/Data\nSolveSetInput( Loop, qB = 30 deg, qC = 35 deg )\nODE()          c/Data\n' "$head" > again.mg
"$mgc" again.mg 2>/dev/null && ./again -q
check "a SolveSetInput after the Input :=: b/Data open at 90 deg, c/Data closed again at 74.47751 ($(row1 b/Data.1); $(row1 c/Data.1))" \
    test "$(row1 b/Data.1)" = "90.00000 45.52249" -a "$(row1 c/Data.1)" = "74.47751 45.52249" -a "$(loop c/Data.1)" = closed
# both names re-set: no solve at all (a guess far from any assembly does not fail the run)
printf '%s\nODE()          a/Data\nInput          qB := 90 deg, qC := 20 deg\nODE()          b/Data\n' "$head" > both.mg
"$mgc" both.mg 2>/dev/null && ./both -q --set "Ln=6 m" 2>err.txt; rc=$?
check "qB and qC re-set, --set Ln=6 m (out of reach): a/Data fails to converge, exit 1 (got $rc)" test $rc -eq 1
./both -q --run b/Data --set "Ln=6 m" --out nb 2>err.txt; rc=$?
check "  ... --run b/Data alone: no solve, exit 0 (got $rc), starts at 90 deg, 20 deg" \
    test $rc -eq 0 -a "$(row1 nb/b/Data.1)" = "90.00000 20.00000"
exit $fail
