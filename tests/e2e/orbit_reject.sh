#!/bin/sh
# tests/e2e/orbit_reject.sh - Test 1a of /work/shared/docs/acceptance-orbit.md (section 1.2): the
# user's sample block, saved verbatim as orbit.mg, is rejected. mgc exits 1, its diagnostics (first
# lines `orbit.mg:L:C: ...`) are exactly the three of 1.2 in order, each followed by its source line
# and a caret line (language.md "Diagnostics"), and nothing is left behind: no orbit.c, no ./orbit,
# no temporary file.
# Runs in a scratch directory (tests/run.sh sets MGC_TOP and MGC).
set -u
. "$(dirname "$0")/lib/common.sh"
[ -x "$mgc" ] || { echo "FAIL mgc is not built: $mgc (run make)"; exit 1; }

# mgc runs in run/, which holds only orbit.mg; its output is kept next to run/
rm -rf run && mkdir run || exit 1
cat >run/orbit.mg <<'EOF'
Constant G = 6.67E-11 N*m^2/kg^2, mE = 5.97E24 kg, m = 200 kg
Variable r'', theta''
r'' = r * theta'^2 - G * mE / r^2
theta'' = -2 * theta' * r' / r
Input theta = 0 degrees, theta' = 0.3 rad/hour, r = 42108 km, r' = 0 km/hour
Input tFinal = 48 hours, tStep = 0.2 hours, absError = 1.0E-7
OutputPlot x = r*cos(theta); y = r*sin(theta)
Output t hours, theta degrees, r km, x km, y km, HConstant kg*m^2/sec, KePe Joules
EOF

(cd run && "$mgc" orbit.mg) >stdout.txt 2>stderr.txt
rc=$?
echo "mgc orbit.mg: exit status $rc; stderr:"
sed 's/^/     | /' stderr.txt
check "mgc orbit.mg exits 1 (got $rc)" test $rc -eq 1
check "nothing on stdout" test ! -s stdout.txt

cat >want.diag <<'EOF'
orbit.mg:7:14: error: '=' is not allowed in an Output list; define 'x' in its own statement first
orbit.mg:8:50: error: 'HConstant' is not declared
orbit.mg:8:72: error: 'KePe' is not declared
EOF
grep -E '^orbit\.mg:[0-9]+:[0-9]+: ' stderr.txt >got.diag
if cmp -s want.diag got.diag; then echo "ok   the diagnostics are exactly the three of 1.2, in order"
else echo "FAIL the diagnostics differ from 1.2 (- expected, + got):"; diff want.diag got.diag | sed 's/^/     /'; fail=1; fi

# Each first line is followed by the source line it points into and a caret line. The layout of
# those two lines is free; checked: the next line contains source line L as typed, and the one after
# is blanks and '^'s whose first '^' is under column C of that source text.
awk -v src=run/orbit.mg '
    BEGIN { while ((getline l < src) > 0) S[++ns] = l }
    { L[NR] = $0 }
    END {
        ok = 1; ndiag = 0
        for (i = 1; i <= NR; i++) {
            if (L[i] !~ /^orbit\.mg:[0-9]+:[0-9]+: /) continue
            ndiag++
            split(L[i], p, ":"); line = p[2] + 0; col = p[3] + 0
            s = (i + 1 <= NR) ? L[i + 1] : ""; c = (i + 2 <= NR) ? L[i + 2] : ""
            at = index(s, S[line])
            if (line < 1 || line > ns || at == 0) {
                printf "     %s\n       is not followed by source line %d\n", L[i], line; ok = 0; continue }
            if (c !~ /^[ \t]*\^+[ \t]*$/) {
                printf "     %s\n       has no caret line after its source line: [%s]\n", L[i], c; ok = 0; continue }
            caret = index(c, "^"); want = at + col - 1; n = gsub(/\^/, "^", c)
            printf "     line %d col %d: source line follows, %d caret(s) from character %d (expected %d)\n", line, col, n, caret, want
            if (caret != want) ok = 0
        }
        exit (ok && ndiag > 0) ? 0 : 1
    }
' stderr.txt
check "each diagnostic is followed by its source line and a caret line under its column" test $? -eq 0

left=$(ls -A run | tr '\n' ' ')
echo "     run/ holds: $left"
check "no orbit.c is written" test ! -e run/orbit.c
check "no ./orbit is built" test ! -e run/orbit
check "no temporary file is left (run/ holds only orbit.mg)" test "$left" = "orbit.mg "

[ $fail = 0 ] && echo "orbit_reject: all criteria hold"
exit $fail
