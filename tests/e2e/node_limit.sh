#!/bin/sh
# tests/e2e/node_limit.sh - language.md 0.12's node limit: a statement whose expansion (by
# Expand, by differentiation, ...) would exceed 10^8 expression nodes is `expression too
# large`, exit 1, and fails like any other statement (a later use of its name is not
# reported).  Building 10^8 nodes takes minutes and about 10 GB, so the test lowers the limit
# with mgc's internal environment variable MGC_NODE_LIMIT (docs/design.md, "Resource limits"),
# and checks that the same scripts compile without it.
set -u
. "$(dirname "$0")/lib/common.sh"
unset MGC_NODE_LIMIT
# the first line of err.txt, and how many error lines it has
first() { grep -E '^[^ ]+:[0-9]+:[0-9]+: ' err.txt | head -1; }
nerr() { grep -cE '^[^ ]+:[0-9]+:[0-9]+: error: ' err.txt; }

# Expand of a product of 8 sums: 165 terms, some 190 nodes made (sym/diff.c gathers the like
# terms of each product of two sums as they come)
cat > expand.mg <<'EOF'
Variable x, y, z
e = Expand((x+y+z+1)*(x+y+z+2)*(x+y+z+3)*(x+y+z+4)*(x+y+z+5)*(x+y+z+6)*(x+y+z+7)*(x+y+z+8))
f = e + 1
g = x + 2
EOF
"$mgc" --echo expand.mg >out.txt 2>err.txt
check "Expand of 8 sums, no limit set: exit 0" test $? -eq 0
check "... e has its 165 terms" sh -c "test \$(grep '^-> ([0-9]*) e = ' out.txt | tr '+' '\n' | wc -l) -eq 165"
MGC_NODE_LIMIT=100 "$mgc" --echo expand.mg >out.txt 2>err.txt
rc=$?
check "Expand of 8 sums, limit 100 nodes: exit 1 (not a signal: $rc)" test $rc -eq 1
check "... expression too large at the Expand" test "$(first)" = "expand.mg:2:5: error: expression too large"
check "... one error: f = e + 1 does not report e again ($(nerr))" test "$(nerr)" -eq 1
check "... the next statement runs (g = x + 2)" grep -q '^-> ([0-9]*) g = x + 2$' out.txt

# a derivative: 1,000 nested sin are 1,000 nodes, their derivative (a product of 1,000 cos)
# some 2,000 more; with a limit of 1,500 the definition passes and D fails
{
    echo "Variable x"
    echo "s = $(awk 'BEGIN { for (i = 0; i < 1000; i++) printf "sin("; printf "x"; for (i = 0; i < 1000; i++) printf ")" }')"
    echo "h = D(s, x)"
    echo "k = h + 1"
} > deriv.mg
"$mgc" --echo deriv.mg >out.txt 2>err.txt
check "D of 1,000 nested sin, no limit set: exit 0" test $? -eq 0
MGC_NODE_LIMIT=1500 "$mgc" deriv.mg >out.txt 2>err.txt
rc=$?
check "D of 1,000 nested sin, limit 1500 nodes: exit 1 (not a signal: $rc)" test $rc -eq 1
check "... expression too large at the D" test "$(first)" = "deriv.mg:3:5: error: expression too large"
check "... one error ($(nerr))" test "$(nerr)" -eq 1

# an ODE whose right-hand side is over the limit: no program, nothing written
cat > ode.mg <<'EOF'
Variable x'
x' = -Expand((x+1)*(x+2)*(x+3)*(x+4)*(x+5)*(x+6)*(x+7)*(x+8)*(x+9)*(x+10)*(x+11)*(x+12))/1e9
Input x = 0.1, tFinal = 1, tStep = 0.5
Output t, x
ODE() ode
EOF
MGC_NODE_LIMIT=50 "$mgc" ode.mg >out.txt 2>err.txt
rc=$?
check "ODE over the limit: exit 1 ($rc)" test $rc -eq 1
check "... expression too large at line 2" sh -c "first() { grep -E '^[^ ]+:[0-9]+:[0-9]+: ' err.txt | head -1; }; first | grep -q '^ode.mg:2:[0-9]*: error: expression too large\$'"
check "... no ode.c, no program" test ! -e ode.c -a ! -e ode
"$mgc" ode.mg >out.txt 2>err.txt && ./ode -q
check "... the same ODE without the limit builds and runs" test $? -eq 0
exit $fail
