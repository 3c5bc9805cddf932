#!/bin/sh
# tests/e2e/orbit_echo.sh - the transcript of the completed orbit (acceptance-orbit.md 1.4,
# language.md 11.1): `mgc --echo orbit.mg` echoes every source line as `   (n) text` and prints the
# responses `-> (n) name = value` numbered 4, 6, 10, 12, 14 for r'', theta'', y, HConstant and KePe
# (the response for x is suppressed by its ';'), each followed by one empty line.
# Values may be any mathematically equal text: only the names and numbers of responses are compared.
# Runs in a scratch directory (tests/run.sh sets MGC_TOP and MGC).
set -u
. "$(dirname "$0")/lib/common.sh"
[ -x "$mgc" ] || { echo "FAIL mgc is not built: $mgc (run make)"; exit 1; }
[ -f "$top/inputs/orbit.mg" ] || { echo "FAIL $top/inputs/orbit.mg is missing"; exit 1; }

rm -rf run && mkdir run || exit 1
cp "$top/inputs/orbit.mg" run/
(cd run && "$mgc" --echo orbit.mg) >echo.txt 2>stderr.txt
rc=$?
echo "mgc --echo orbit.mg: exit status $rc; transcript:"
sed 's/^/     | /' echo.txt
check "mgc --echo orbit.mg exits 0 (got $rc)" test $rc -eq 0
check "nothing on stderr" test ! -s stderr.txt
sed 's/^/     stderr: /' stderr.txt

# The responses: number and name.
sed -n 's/^-> (\([0-9]*\)) \([^ =]*\) = ..*$/\1 \2/p' echo.txt >got.resp
cat >want.resp <<'EOF'
4 r''
6 theta''
10 y
12 HConstant
14 KePe
EOF
echo "     responses: $(tr '\n' ',' <got.resp | sed 's/,$//; s/,/, /g')"
if cmp -s want.resp got.resp; then echo "ok   the responses are (4) r'', (6) theta'', (10) y, (12) HConstant, (14) KePe"
else echo "FAIL the responses differ (- expected, + got):"; diff want.resp got.resp | sed 's/^/     /'; fail=1; fi
check "every response line has the form '-> (n) name = value'" \
    test "$(grep -c '^->' echo.txt)" -eq "$(wc -l <got.resp)"

# The whole transcript with the response values masked: source lines echoed as typed (comments
# included) with their numbers, blank lines not echoed, one empty line after each line with responses.
sed 's/^\(-> ([0-9]*) [^ =]*\) = ..*$/\1 = VALUE/' echo.txt >got.skel
cat >want.skel <<'EOF'
   (1) Constant G = 6.67E-11 N*m^2/kg^2, mE = 5.97E24 kg, m = 200 kg
   (2) Variable r'', theta''
   (3) r'' = r * theta'^2 - G * mE / r^2
-> (4) r'' = VALUE

   (5) theta'' = -2 * theta' * r' / r
-> (6) theta'' = VALUE

   (7) Input theta = 0 degrees, theta' = 0.3 rad/hour, r = 42108 km, r' = 0 km/hour
   (8) Input tFinal = 48 hours, tStep = 0.2 hours, absError = 1.0E-7
   (9) x = r*cos(theta);  y = r*sin(theta)
-> (10) y = VALUE

   (11) HConstant = m*r^2*theta'                              % angular momentum of Q about O, part (d)
-> (12) HConstant = VALUE

   (13) KePe = 0.5*m*(r'^2 + (r*theta')^2) - G*m*mE/r         % mechanical energy, part (c)
-> (14) KePe = VALUE

   (15) OutputPlot x km, y km
   (16) Output t hours, theta degrees, r km, x km, y km, HConstant kg*m^2/sec, KePe Joules
EOF
if cmp -s want.skel got.skel; then echo "ok   source lines are echoed as '   (n) text', numbered 1..16 with the responses"
else echo "FAIL the transcript differs (- expected, + got; response values masked):"; diff want.skel got.skel | sed 's/^/     /'; fail=1; fi

[ $fail = 0 ] && echo "orbit_echo: all criteria hold"
exit $fail
