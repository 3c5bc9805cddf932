#!/bin/sh
# tests/e2e/check_input.sh - mgc --check compares every Solve and SolveDt at the Input state (after
# SolveSetInput) and at 3 states near it that satisfy the SolveSetInput equations (issue 25),
# where random states, which violate configuration constraints, see nothing wrong.
#  1. inputs/whipple_bicycle.mg: its SolveDt against the rolling equations solved numerically,
#     within 1e-12 at the 4 states (measured 5.6e-16).
#  2. With MGC_SOLVE_IN_ORDER=1 (internal: the elimination of before issue 25, in the given row
#     order with the first pivot that is not 0 at random states) and the front rows Ay Ax Az,
#     and Ax Ay Az: the random states agree (Gibbs-Appell within 1e-8, as --check passed the
#     broken model then), the Input-state comparison does not (above 1e-6; inf for Ax Ay Az).
set -u
. "$(dirname "$0")/lib/common.sh"
src="$top/inputs/whipple_bicycle.mg"
cp "$src" wb.mg
"$mgc" --check --no-build wb.mg 2>/dev/null > chk.txt || { echo "FAIL: mgc --check"; exit 1; }
cat chk.txt
line() { grep "^check: SolveDt of line [0-9]* and its equations solved numerically: max relative difference .* at the Input state and 3 states near it that satisfy SolveSetInput\$" "$1" \
    | sed 's/.*max relative difference \([^ ]*\) .*/\1/'; }
dv=$(line chk.txt)
check "the bicycle's SolveDt at the Input state and 3 consistent states: $dv <= 1e-12" \
    awk -v d="$dv" 'BEGIN { exit !(d != "" && d + 0 <= 1e-12) }'
for o in "Ay Ax Az" "Ax Ay Az"; do
    set -- $o
    sed -e "s/^\(Roll\[3\] = Dot( CF.GetVelocity(N), \)Ay>/\1$1>/" \
        -e "s/^\(Roll\[4\] = Dot( CF.GetVelocity(N), \)Az>/\1$2>/" -e "s/^\(Roll\[5\] = Dot( CF.GetVelocity(N), \)Ax>/\1$3>/" "$src" > o.mg
    MGC_SOLVE_IN_ORDER=1 "$mgc" --check --no-build o.mg 2>/dev/null > o.txt
    grep "Gibbs-Appell\|SolveDt" o.txt
    g=$(sed -n "s/^check: Gibbs-Appell's method and the script's equations: max relative difference \([^ ]*\) .*/\1/p" o.txt)
    dv=$(line o.txt)
    check "rows $o solved in order: the random states pass ($g <= 1e-8)" awk -v d="$g" 'BEGIN { exit !(d != "" && d + 0 <= 1e-8) }'
    check "  ... the Input state does not ($dv > 1e-6)" awk -v d="$dv" 'BEGIN { exit !(d == "inf" || d + 0 > 1e-6) }'
done
exit $fail
