#!/bin/sh
# tests/e2e/fail_blowup.sh - language.md 10.5: x' = x^2, x(0) = 1 reaches infinity at t = 1.
# The program reports `NAME: error at t = <%E>: reason` and `NAME: state: x = <%E>`, keeps every
# row it wrote before the failure (t = 0, 0.01, ..., 0.99, all finite, none after) and exits 1;
# with either CVODE method. Then the same for a NaN: x' = -1/sqrt(x), x(0) = 1 reaches x = 0
# at t = 2/3 (rows up to 0.66), after which the derivative is not a number.
set -u
. "$(dirname "$0")/lib/common.sh"
[ -f "$top/build/libmgrt.a" ] || { echo "build/libmgrt.a is not built"; exit 77; }
cat > blowup.mg <<'EOF2'
Variable x'
x' = x^2
Input x = 1, tFinal = 2, tStep = 0.01
ODE() blowup
EOF2
"$mgc" blowup.mg >out.txt 2>err.txt
check "mgc builds blowup" test $? -eq 0 -a -x blowup -a ! -s err.txt
[ -x blowup ] || { cat err.txt; exit 1; }

for method in adams bdf; do
    ./blowup --no-plot --method $method >out.txt 2>err.txt
    rc=$?
    check "$method: exit 1" test $rc -eq 1
    check "$method: two lines on stderr" test "$(wc -l <err.txt)" -eq 2
    e=$(sed -n 1p err.txt); s=$(sed -n 2p err.txt)
    echo "     | $e"; echo "     | $s"
    check "$method: 'blowup: error at t = <%E>: ...'" \
        sh -c 'echo "$1" | grep -Eq "^blowup: error at t = [0-9]\.[0-9]{6}E[-+][0-9]{2}: ."' - "$e"
    t=$(echo "$e" | sed -n 's/^blowup: error at t = \([^:]*\):.*/\1/p')
    check "$method: the failure is at t in [0.99, 1.01] (t = $t)" awk -v t="$t" 'BEGIN { exit !(t >= 0.99 && t <= 1.01) }'
    check "$method: 'blowup: state: x = <%E>'" \
        sh -c 'echo "$1" | grep -Eq "^blowup: state: x = -?([0-9]\.[0-9]{6}E[-+][0-9]{2,3}|inf|nan)$"' - "$s"
    # rows: t_i = 0.01 i for i = 0..99, finite, and nothing after the failure
    check "$method: blowup.1 has the rows t = 0 .. 0.99, finite, and none after" awk '
        NR <= 5 { next }
        { i = NR - 6; if ($1 - 0.01 * i > 1e-9 || 0.01 * i - $1 > 1e-9) exit 1
          if ($2 !~ /^[0-9]\.[0-9][0-9][0-9][0-9][0-9][0-9]E[-+][0-9][0-9]$/) exit 1
          n++ }
        END { exit !(n == 100) }' blowup.1
    check "$method: stdout has the same rows as blowup.1" sh -c 'tail -n +3 blowup.1 | cmp -s - out.txt'
done
cat > nanx.mg <<'EOF2'
Variable x'
x' = -1/sqrt(x)
Input x = 1, tFinal = 2, tStep = 0.01
ODE() nanx
EOF2
"$mgc" nanx.mg >out.txt 2>err.txt
check "mgc builds nanx" test $? -eq 0 -a -x nanx
for method in adams bdf; do
    ./nanx -q --no-plot --method $method >out.txt 2>err.txt
    rc=$?
    check "nanx $method: exit 1" test $rc -eq 1
    e=$(sed -n 1p err.txt); s=$(sed -n 2p err.txt)
    echo "     | $e"; echo "     | $s"
    check "nanx $method: 'nanx: error at t = <%E>: ...'" \
        sh -c 'echo "$1" | grep -Eq "^nanx: error at t = [0-9]\.[0-9]{6}E[-+][0-9]{2}: ."' - "$e"
    t=$(echo "$e" | sed -n 's/^nanx: error at t = \([^:]*\):.*/\1/p')
    check "nanx $method: the failure is at t in [0.66, 0.68] (t = $t)" awk -v t="$t" 'BEGIN { exit !(t >= 0.66 && t <= 0.68) }'
    check "nanx $method: 'nanx: state: x = <%E>'" \
        sh -c 'echo "$1" | grep -Eq "^nanx: state: x = -?([0-9]\.[0-9]{6}E[-+][0-9]{2,3}|inf|nan)$"' - "$s"
    check "nanx $method: nanx.1 has the rows t = 0 .. 0.66, finite, and none after" awk '
        NR <= 5 { next }
        { i = NR - 6; if ($1 - 0.01 * i > 1e-9 || 0.01 * i - $1 > 1e-9) exit 1
          if ($2 !~ /^-?[0-9]\.[0-9][0-9][0-9][0-9][0-9][0-9]E[-+][0-9][0-9]$/) exit 1
          n++ }
        END { exit !(n == 67) }' nanx.1
done
exit $fail
