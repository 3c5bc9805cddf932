#!/bin/sh
# language.md 11.1 "Large responses": a response whose line would pass 20,000 characters is
# printed with z-lines before it.  tests/e2e/lib/zcheck.c reads each transcript back: every
# line within the limit, every z defined once and before its use, and every response equal
# (at 3 random points, to 1e-9 of the magnitudes of its terms) to the same response in the
# transcript without z's (MGC_LINE_LIMIT=1000000000, internal).
#   1. Kane's equations of a 5-body 3-D chain (bench/gen_chain.sh chain3d 5): Kane[4] is
#      30,291 characters written out; the transcript has z's, the 4-body chain's none.
#   2. A small script with lines of at most 200 characters (MGC_LINE_LIMIT=200): z's are
#      reused by a later response, dropped when a name they are built from is defined again
#      (a := ...: zcheck's values would differ if an old z were used), the script's own z2 is
#      skipped, a statement ending with ';' prints no z, and Save NAME.all writes the same
#      lines as --echo.
set -u
. "$(dirname "$0")/lib/common.sh"
cc=${CC:-cc}
$cc -O2 -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -o zcheck "$top/tests/e2e/lib/zcheck.c" -lm ||
    { echo "FAIL: zcheck does not build"; exit 1; }

# ---- 1. a chain's Kane equations ----
for n in 4 5; do
    sh "$top/bench/gen_chain.sh" chain3d $n ode c$n > c$n.mg
    "$mgc" --no-build --echo c$n.mg > c${n}_z.txt || { echo "FAIL: mgc --echo c$n.mg"; exit 1; }
    MGC_LINE_LIMIT=1000000000 "$mgc" --no-build --echo c$n.mg > c${n}_plain.txt ||
        { echo "FAIL: mgc --echo c$n.mg without z's"; exit 1; }
    check "chain3d n=$n: every line at most 20,000 characters, z's defined before use, responses equal" \
        ./zcheck c${n}_z.txt c${n}_plain.txt
done
check "chain3d n=4 (longest response 10,697 characters): no z's, the transcript unchanged" cmp -s c4_z.txt c4_plain.txt
longest=$(awk '{ if (length($0) > m) m = length($0) } END { print m }' c5_plain.txt)
check "chain3d n=5: a response of $longest characters written out (more than 20,000)" test "$longest" -gt 20000
nz=$(grep -c '^-> ([0-9]*) z[0-9]* = ' c5_z.txt)
check "chain3d n=5: $nz z's" test "$nz" -gt 0
# the z's are numbered 1, 2, ... in order, each line numbered like any response
check "chain3d n=5: z1, z2, ... in order with consecutive (n)" awk '
    /^-> \([0-9]+\) / { n = substr($2, 2) + 0; if (last && n != last + 1) bad = 1; last = n }
    /^   \([0-9]+\) / { n = substr($1, 2) + 0; if (last && n != last + 1) bad = 1; last = n }
    /^-> \([0-9]+\) z[0-9]+ = / { k = substr($3, 2) + 0; if (k != ++z) bad = 1 }
    END { exit bad }' c5_z.txt

# ---- 2. reuse, redefinition, the script's names, ';', Save ----
cat > small.mg <<'EOF'
NewtonianFrame N
Variable q1'', q2''
Constant a, b, z2 = 3
Y1 = Expand( (a*sin(q1) + b*cos(q2) + q1*q2)^3 )
Y2 = Y1*sin(q1) + Expand( (a*sin(q1) + b*cos(q2) + q1*q2)^3 )*cos(q2)
Quiet = Expand( (a*cos(q1) + b*sin(q2) + q1 - q2)^3 );
a := 2*b + q2
Y3 = Expand( (a*sin(q1) + b*cos(q2) + q1*q2)^3 )*cos(q2)
Y4 = Y3 + Explicit(Y2) + z2
Save small.all
EOF
MGC_LINE_LIMIT=200 "$mgc" --no-build --echo small.mg > small_z.txt || { echo "FAIL: mgc --echo small.mg"; exit 1; }
mv small.all small_z.all
MGC_LINE_LIMIT=1000000000 "$mgc" --no-build --echo small.mg > small_plain.txt
check "lines of at most 200: z's defined before use, responses equal (the redefined a included)" \
    ./zcheck -l 200 small_z.txt small_plain.txt
# Y2 reuses Y1's z's: its own line names no new z
check "Y2 is printed with Y1's z's, without new ones" awk '
    /^-> \([0-9]+\) Y1 = / { y1 = 1 } /^   \([0-9]+\) Y2 = / { in2 = 1 }
    in2 && /^-> \([0-9]+\) z[0-9]+ = / { bad = 1 } /^-> \([0-9]+\) Y2 = / { in2 = 0; if ($0 !~ /z[0-9]/) bad = 1 }
    END { exit !y1 || bad }' small_z.txt
# after a := ..., Y3 (the same expression as a part of Y2) uses no z whose line mentions a
check "after a := ..., no z defined with the old a is used" awk '
    /^-> \([0-9]+\) z[0-9]+ = / { name = $3; txt = $0; sub(/^[^=]*= /, "", txt)
        hasa[name] = (txt ~ /(^|[^A-Za-z0-9_])a([^A-Za-z0-9_]|$)/) || olduse(txt); old[name] = !redef }
    /^-> \([0-9]+\) a = / { redef = 1 }
    redef && /^-> \([0-9]+\) Y[34] = / { n = split($0, w, /[^A-Za-z0-9_]+/)
        for (i = 1; i <= n; i++) if ((w[i] in old) && old[w[i]] && hasa[w[i]]) bad = 1 }
    function olduse(t,   n, w, i) { n = split(t, w, /[^A-Za-z0-9_]+/)
        for (i = 1; i <= n; i++) if ((w[i] in hasa) && hasa[w[i]]) return 1; return 0 }
    END { exit bad }' small_z.txt
check "the script's z2 is not a z of the transcript" sh -c '! grep -q "^-> ([0-9]*) z2 = " small_z.txt && grep -q "^-> ([0-9]*) z3 = " small_z.txt'
check "the statement ending with ';' prints no z-line" awk '
    /^   \([0-9]+\) Quiet/ { q = 1; next } q && /^-> / { bad = 1 } /^   \([0-9]+\) a := / { q = 0 } END { exit bad }' small_z.txt
check "Save small.all writes the --echo transcript" sh -c 'head -c "$(wc -c < small_z.all)" small_z.txt | cmp -s - small_z.all'
exit $fail
