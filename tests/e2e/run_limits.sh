#!/bin/sh
# tests/e2e/run_limits.sh - the run limits of language.md 10.5 (issue 16): a run whose print
# times exceed --max-rows rows (default 10^7) is refused before it writes anything, exit 2,
# with the exact message of 10.5; --max-rows N raises the limit; a closed standard output
# (`./pend | head -3`) only ends the screen rows: the run writes its files completely, exit 0.
set -u
. "$(dirname "$0")/lib/common.sh"
mkdir -p limits && cd limits || exit 1
cat > pend.mg <<'EOF2'
NewtonianFrame N
Particle Q
Constant L = 1 m, g = 9.81 m/s^2
Variable phi''
Q.SetMass(m = 1 kg)
phi'' = -g/L*sin(phi)
Input phi = 30 deg, phi' = 0 rad/s, tFinal = 10 s
Output t sec, phi deg
ODE() pend
EOF2
"$mgc" pend.mg >out.txt 2>err.txt || { cat err.txt; echo "FAIL mgc pend.mg"; exit 1; }

# 10.5's example, exactly: tFinal = 10, tStep = 1e-9 gives 10^10 + 1 print times
./pend --set tStep=1e-9 >out.txt 2>err.txt
rc=$?
check "tStep=1e-9: exit 2" test $rc -eq 2
check "tStep=1e-9: the message of 10.5" test "$(cat err.txt)" = \
    "pend: error: tFinal and tStep give 1.000000E+10 rows; the limit is 10000000 (raise it with --max-rows N)"
check "tStep=1e-9: no file written, nothing on stdout" sh -c '! ls pend.1* >/dev/null 2>&1 && ! test -s out.txt'

# the issue's case: 1e300 / 1e-300 rows overflow to infinity and are refused too
./pend --set tFinal=1e300 --set tStep=1e-300 >out.txt 2>err.txt
rc=$?
check "tFinal=1e300 tStep=1e-300: exit 2, no file" sh -c "test $rc -eq 2 && ! ls pend.1* >/dev/null 2>&1"
check "tFinal=1e300 tStep=1e-300: the message" grep -q "^pend: error: tFinal and tStep give .* rows; the limit is 10000000 (raise it with --max-rows N)$" err.txt

# 10^7 + 1 rows is one too many; --max-rows 10000001 would allow it (not run: 300 MB)
./pend --set tStep=1e-6 >out.txt 2>err.txt
check "10^7 + 1 rows: exit 2" test $? -eq 2
check "10^7 + 1 rows: counted exactly" grep -q "give 1.000000E+07 rows; the limit is 10000000 " err.txt

# --max-rows lowers and raises the limit: 101 rows (tStep = tFinal/100)
./pend -q --max-rows 100 >out.txt 2>err.txt
check "--max-rows 100, 101 rows: exit 2" test $? -eq 2
check "--max-rows 100: the message names the limit" test "$(cat err.txt)" = \
    "pend: error: tFinal and tStep give 1.010000E+02 rows; the limit is 100 (raise it with --max-rows N)"
./pend -q --max-rows 101 >out.txt 2>err.txt
check "--max-rows 101, 101 rows: exit 0" test $? -eq 0
check "--max-rows 101: 101 rows written" test "$(sed 1,5d pend.1 | wc -l)" -eq 101
rm -f pend.1
./pend -q --max-rows=20000000 --set tStep=1e-6 --set tFinal=2e-5 >out.txt 2>err.txt
check "--max-rows=N form: exit 0, 21 rows" sh -c "test $? -eq 0 && test \$(sed 1,5d pend.1 | wc -l) -eq 21"
for bad in 0 -5 1.5 x 1e400 ""; do
    ./pend -q --max-rows "$bad" >out.txt 2>err.txt
    check "--max-rows '$bad': exit 2" sh -c "test $? -eq 2 && grep -q '^pend: error: --max-rows takes a whole number of rows' err.txt"
done
./pend --help >out.txt 2>err.txt
check "--help lists --max-rows and its default" grep -q -- "--max-rows N .*(default 10000000)" out.txt

# a closed standard output ends only the screen rows: 100001 rows (3 MB) through `head -3`,
# which exits after the first pipe buffer, while the files still get every row
rm -rf ref && mkdir ref
./pend -q --out ref --set tStep=1e-4 2>err.txt
check "reference run: exit 0" test $? -eq 0
{ ./pend --set tStep=1e-4 2>err.txt; echo $? >rc.txt; } | head -3 >head.txt
check "./pend | head -3: exit 0 (no SIGPIPE)" test "$(cat rc.txt)" -eq 0
check "./pend | head -3: nothing on stderr" test ! -s err.txt
check "./pend | head -3: head saw the header" test "$(wc -l <head.txt)" -eq 3
check "./pend | head -3: pend.1 complete (100001 rows) and equal to the -q run" \
    sh -c 'test $(sed 1,5d pend.1 | wc -l) -eq 100001 && cmp -s pend.1 ref/pend.1'
# a standard output that cannot be written (a full device): one warning, the files complete
if [ -w /dev/full ]; then
    rm -f pend.1
    ./pend --set tStep=1e-4 >/dev/full 2>err.txt
    check "stdout on /dev/full: exit 0" test $? -eq 0
    check "stdout on /dev/full: one warning" test "$(cat err.txt)" = \
        "pend: warning: cannot write to standard output: No space left on device; the screen rows end here"
    check "stdout on /dev/full: pend.1 complete" cmp -s pend.1 ref/pend.1
fi
exit $fail
