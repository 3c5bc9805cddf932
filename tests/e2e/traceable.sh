#!/bin/sh
# Traceable code (issue 9, and issue 17 for the other targets): in generated/orbit.c and in the
# C, the MATLAB/Octave file (NAME.m) and the Python file (NAME.py) of two Kane models of inputs/
# (orbit_kane, double_pendulum_kane), every derivative assignment dy[i] = ... (dy(i) = ... in
# MATLAB) and every output column col[k] = ... carries a FILE.mg:LINE comment (/* */ in C, %
# in MATLAB, # in Python; on its line or the line before), naming the script's base name; and
# the named line of the script holds the text the comment quotes (compared with blanks removed).
set -u
fail=0
for b in orbit_kane double_pendulum_kane; do
    "$MGC" --no-build "$MGC_TOP/inputs/$b.mg" && "$MGC" -o "$b.m" "$MGC_TOP/inputs/$b.mg" &&
        "$MGC" -o "$b.py" "$MGC_TOP/inputs/$b.mg" || exit 1
done
for c in "$MGC_TOP/generated/orbit.c" orbit_kane.c double_pendulum_kane.c orbit_kane.m double_pendulum_kane.m \
         orbit_kane.py double_pendulum_kane.py; do
    file=$(basename "$c"); base=${file%.*}; mg="$MGC_TOP/inputs/$base.mg"
    case $file in
        *.c) assign='^    (dy|col)\[[0-9]+\] = '; cstart='/\* '; close=' *\*/.*$' ;;
        *.m) assign='^(dy|col)\([0-9]+\) = '; cstart='% '; close='$' ;;
        *.py) assign='^    (dy|col)\[[0-9]+\] = '; cstart='# '; close='$' ;;
    esac
    awk -v mg="$mg" -v base="$base.mg" -v cfile="$file" -v assign="$assign" -v cstart="$cstart" -v cend="$close" '
        BEGIN { n = 0; while ((getline line < mg) > 0) { n++; src[n] = line } }
        function strip(s) { gsub(/[ \t]/, "", s); return s }
        function check(comment, what,    rest, ln, text) {
            if (comment !~ (cstart base ":[0-9]+")) { printf "FAIL %s: %s has no %s:LINE comment\n", cfile, what, base; bad = 1; return }
            rest = comment; sub(".*" cstart base ":", "", rest); ln = rest + 0
            text = rest; sub(/^[0-9]+ */, "", text); sub(cend, "", text)
            if (ln < 1 || ln > n) { printf "FAIL %s: %s names line %d\n", cfile, what, ln; bad = 1; return }
            if (index(strip(src[ln]), strip(text)) == 0) { printf "FAIL %s: line %d of %s does not hold \"%s\"\n", cfile, ln, base, text; bad = 1; return }
            checked++
        }
        $0 ~ assign {
            what = $1
            if ($0 ~ (cstart base ":")) check($0, what); else check(prev, what)
        }
        { prev = $0 }
        END { printf "%s: %d equations and columns traced to %s\n", cfile, checked, base; exit bad || checked == 0 }' "$c" || fail=1
done
exit $fail
