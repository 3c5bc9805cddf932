#!/bin/sh
# tests/e2e/session_commands.sh - the session commands of language.md 11.2 that change what mgc
# prints or writes: SetDigits( n ) (the numbers of later responses with n significant digits,
# 1 to 17, 7 by default), PlotOutput (a synonym of OutputPlot: the same table and plot script)
# and Code ODE() NAME, Code ODE( eqs, ... ) NAME (the older spelling of the ODE statement: the
# same program, tables and diagnostics as ODE()).
set -u
. "$(dirname "$0")/lib/common.sh"

# ---- SetDigits ----
cat > digits.mg <<'EOM'
a = 2.0^0.5
SetDigits( 15 )
b = 2.0^0.5
c = 1.0/3
d = 1.5E8*2.0^0.5
SetDigits( 3 )
e = 2.0^0.5*1E-5
SetDigits( 7 )
f = 1.0/3
EOM
"$mgc" --echo digits.mg >echo.txt 2>err.txt
check "SetDigits: accepted, no diagnostic" test $? -eq 0 -a ! -s err.txt
resp() { awk -v n="$1" '$1 == "->" && $3 == n { print $5 }' echo.txt; }
check "7 digits by default: a = 1.414214" test "$(resp a)" = "1.414214"
check "SetDigits(15): b = 1.4142135623731 (1.41421356237310, its trailing zero dropped)" test "$(resp b)" = "1.4142135623731"
check "SetDigits(15): c = 0.333333333333333" test "$(resp c)" = "0.333333333333333"
check "SetDigits(15): d = 2.12132034355964E+08 (an E exponent from 1E7 on)" test "$(resp d)" = "2.12132034355964E+08"
check "SetDigits(3): e = 1.41E-05" test "$(resp e)" = "1.41E-05"
check "SetDigits(7) again: f = 0.3333333" test "$(resp f)" = "0.3333333"
for bad in 0 18 2.5 -3; do
    printf 'SetDigits( %s )\n' "$bad" > bad.mg
    "$mgc" bad.mg 2>err.txt
    check "SetDigits( $bad ): the usage message" grep -q "^bad.mg:1:12: error: SetDigits expects a number of significant digits from 1 to 17$" err.txt
done

# ---- PlotOutput and Code ODE() ----
cat > old.mg <<'EOM'
% a decaying x, with the older spellings of OutputPlot and ODE
Variable x'
x' = -x
Input x = 1, tFinal = 1, tStep = 0.25
PlotOutput t, x
Output t, x, x'
Code ODE() decay
EOM
sed -e 's/^PlotOutput/OutputPlot/' -e 's/^Code ODE()/ODE()/' old.mg > new.mg
mkdir -p a b
cp old.mg a/ && (cd a && "$mgc" old.mg 2>err.txt && ./decay -q --no-plot)
check "PlotOutput, Code ODE() decay: builds and runs ./decay" test $? -eq 0 -a ! -s a/err.txt
cp new.mg b/ && (cd b && "$mgc" new.mg && ./decay -q --no-plot)
for f in decay.1 decay.1.plt decay.2; do
    check "  ... $f as with OutputPlot and ODE()" cmp -s a/$f b/$f
done
check "  ... decay.1 ends at x = exp(-1)" awk 'END { exit !($2 - exp(-1) < 1e-6 && exp(-1) - $2 < 1e-6) }' a/decay.1
# Code ODE( eqs, unknowns ) NAME.c
cat > impl.mg <<'EOM'
Variable x'', F
Zero[1] = x'' + x - F
Zero[2] = F - 0.5*x'
Input x = 1, x' = 0, tFinal = 1
Code ODE( Zero, x'', F ) impl.c
EOM
"$mgc" impl.mg 2>err.txt
check "Code ODE( Zero, x'', F ) impl.c: writes impl.c only" test $? -eq 0 -a -s impl.c -a ! -e impl -a ! -s err.txt
# Code as a name: a keyword only before a word
printf 'Code = 3\n' > name.mg
"$mgc" name.mg 2>err.txt
check "Code = 3: 'Code' is a reserved name (a statement keyword, 0.3)" grep -q "^name.mg:1:1: error: 'Code' is a reserved name$" err.txt
exit $fail
