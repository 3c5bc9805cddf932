#!/bin/sh
# Traceable C (issue 9): in generated/orbit.c and in the C of a Kane model of inputs/
# (orbit_kane, double_pendulum_kane), every derivative assignment dy[i] = ... and every
# output column col[k] = ... carries a /* FILE.mg:LINE ... */ comment (on its line or the
# line before), naming the script's base name; and the named line of the script holds the
# text the comment quotes (compared with blanks removed).
set -u
fail=0
"$MGC" --no-build "$MGC_TOP/inputs/orbit_kane.mg" && "$MGC" --no-build "$MGC_TOP/inputs/double_pendulum_kane.mg" || exit 1
for c in "$MGC_TOP/generated/orbit.c" orbit_kane.c double_pendulum_kane.c; do
    base=$(basename "$c" .c); mg="$MGC_TOP/inputs/$base.mg"
    awk -v mg="$mg" -v base="$base.mg" -v cfile="$(basename "$c")" '
        BEGIN { n = 0; while ((getline line < mg) > 0) { n++; src[n] = line } }
        function strip(s) { gsub(/[ \t]/, "", s); return s }
        function check(comment, what,    rest, ln, text) {
            if (comment !~ ("/\\* " base ":[0-9]+")) { printf "FAIL %s: %s has no %s:LINE comment\n", cfile, what, base; bad = 1; return }
            rest = comment; sub(".*/\\* " base ":", "", rest); ln = rest + 0
            text = rest; sub(/^[0-9]+ */, "", text); sub(/ *\*\/.*$/, "", text)
            if (ln < 1 || ln > n) { printf "FAIL %s: %s names line %d\n", cfile, what, ln; bad = 1; return }
            if (index(strip(src[ln]), strip(text)) == 0) { printf "FAIL %s: line %d of %s does not hold \"%s\"\n", cfile, ln, base, text; bad = 1; return }
            checked++
        }
        /^    (dy|col)\[[0-9]+\] = / {
            what = $1
            if ($0 ~ /\/\* /) check($0, what); else check(prev, what)
        }
        { prev = $0 }
        END { printf "%s: %d equations and columns traced to %s\n", cfile, checked, base; exit bad || checked == 0 }' "$c" || fail=1
done
exit $fail
