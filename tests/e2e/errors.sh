#!/bin/sh
# tests/e2e/errors.sh - every bad script in tests/errors/ gives the diagnostics of language.md.
#
# For each tests/errors/NN_name.mg, in a directory of its own that holds only a copy of it (so
# that messages name just NN_name.mg), runs `mgc NN_name.mg` and checks, against
# tests/errors/NN_name.expect:
#   * the exit status: `# exit N` (default 1);
#   * the diagnostic lines, those of stderr that match `^[^ ]+:[0-9]+:[0-9]+: (error|warning|note): `:
#     the first one is the first line of the .expect that is not a `#` line, and the other lines
#     of the .expect follow among them in order;
#   * `# errors N`: exactly N of them are errors;
#   * every diagnostic line is followed by the source line it names and a caret line whose
#     first '^' is under column COL (language.md "Diagnostics");
#   * nothing on stdout, and when the exit status is not 0, no file left besides the script
#     (no NAME.c, no program, no temporary).
# `# args ARGS` gives mgc options before the file; `# mismatch: ...` documents a case where
# mgc does not yet say what language.md says: the case fails until mgc is fixed, and the
# failure says so.
# Ends with `errors: N cases, P passed, F failed (K of them known mismatches with language.md)`.
set -u
. "$(dirname "$0")/lib/common.sh"
pat='^[^ ]+:[0-9]+:[0-9]+: (error|warning|note): '
export LC_ALL=C
# a hang is a failure too (language.md 0.12), not a stuck test suite
limit=""; command -v timeout >/dev/null 2>&1 && limit="timeout 120"
n=0; pass=0; fail=0; known=0
rm -rf work && mkdir -p work
# A case costs six processes (one awk reads the .expect, another makes every check of the
# diagnostics, the shell finds the files left), so that 140 cases take seconds, not tens.
for mg in "$top"/tests/errors/*.mg; do
    [ -e "$mg" ] || continue
    b=$(basename "$mg" .mg)
    exp="${mg%.mg}.expect"
    n=$((n+1))
    why=""; note=""
    if [ ! -f "$exp" ]; then
        why="no $b.expect"
    else
        # the first `# exit`, `# errors`, `# args` and `# mismatch:` lines of the .expect
        { read -r want_rc; read -r want_err; read -r args; read -r note; } <<END_OF_FIELDS
$(awk 'function first(k, re,   v) { if (!(k in got) && $0 ~ re) { v = $0; sub(re " *", "", v); got[k] = v } }
       { first(1, "^# *exit"); first(2, "^# *errors"); first(3, "^# *args"); first(4, "^# *mismatch:") }
       END { for (k = 1; k <= 4; k++) print got[k] }' "$exp")
END_OF_FIELDS
        want_rc=${want_rc:-1}
        d="work/$b"
        mkdir "$d" && cp "$mg" "$d/"
        # shellcheck disable=SC2086
        (cd "$d" && exec $limit "$mgc" $args "$b.mg") >"work/$b.out" 2>"work/$b.err"
        rc=$?
        if [ "$rc" -ne "$want_rc" ]; then
            why="exit status $rc, expected $want_rc"
        else
            outnz=0; [ -s "work/$b.out" ] && outnz=1
            # the diagnostic lines of stderr (pat) against the lines of the .expect that are not
            # `#` lines; then every diagnostic line followed by the source line it names and a
            # caret line under its column
            why=$(awk -v pat="$pat" -v want_err="$want_err" -v outnz=$outnz '
                FILENAME == ARGV[1] { if ($0 !~ /^#/) w[++nw] = $0; next }
                FILENAME == ARGV[2] { src[FNR] = $0; sub(/\r$/, "", src[FNR]); next }
                $0 ~ pat { dg[++nd] = $0; if ($0 ~ /: error: /) nerr++ }
                cwhy != "" { next }
                state == 1 {
                    if (src[line] ~ /^[\t -~]*$/ && $0 != src[line]) { cwhy = "line " FNR " of stderr is not line " line " of the script"; next }
                    state = 2; next
                }
                state == 2 {
                    if ($0 !~ /^[\t ]*\^+[\t ]*$/) { cwhy = "no caret line after the source line (stderr line " FNR ")"; next }
                    if (index($0, "^") != col) { cwhy = "the caret is at column " index($0, "^") ", the diagnostic says " col; next }
                    state = 0
                }
                $0 ~ pat { split($0, f, ":"); line = f[2] + 0; col = f[3] + 0; state = 1 }
                END {
                    if (nw > 0 && dg[1] != w[1]) { print "first diagnostic is not the expected one"; exit }
                    for (i = 1; i <= nd; i++) if (j < nw && dg[i] == w[j + 1]) j++
                    if (j < nw) { print "the expected diagnostics do not all appear, in this order"; exit }
                    if (want_err != "" && nerr + 0 != want_err + 0) { print nerr + 0 " errors, expected " want_err; exit }
                    if (outnz) { print "output on stdout"; exit }
                    if (cwhy != "") { print cwhy; exit }
                    if (state) print "diagnostic at the end of stderr without its source and caret lines"
                }' "$exp" "$mg" "work/$b.err")
            if [ -z "$why" ] && [ "$rc" -ne 0 ]; then
                left=""
                for x in "$d"/* "$d"/.[!.]* "$d"/..?*; do
                    [ -e "$x" ] || continue
                    [ "${x##*/}" = "$b.mg" ] || left="$left ${x##*/}"
                done
                [ -n "$left" ] && why="files left after a failed run:$left"
            fi
        fi
    fi
    if [ -z "$why" ]; then
        pass=$((pass+1))
    else
        fail=$((fail+1))
        if [ -n "${note:-}" ]; then
            known=$((known+1))
            echo "FAIL $b: $why [known mismatch with language.md: $note]"
        else
            echo "FAIL $b: $why"
        fi
        if [ -f "${exp:-}" ]; then
            grep -v '^#' "$exp" | sed 's/^/     want | /'
            grep -aE "$pat" "work/$b.err" 2>/dev/null | sed 's/^/     got  | /' | head -8
        fi
    fi
done
echo "errors: $n cases, $pass passed, $fail failed ($known of them known mismatches with language.md)"
[ "$n" -ge 40 ] || { echo "fewer than 40 cases"; exit 1; }
[ $fail -eq 0 ]
