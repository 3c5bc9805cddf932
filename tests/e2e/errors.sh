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
mkdir -p work
for mg in "$top"/tests/errors/*.mg; do
    [ -e "$mg" ] || continue
    b=$(basename "$mg" .mg)
    exp="${mg%.mg}.expect"
    n=$((n+1))
    why=""
    if [ ! -f "$exp" ]; then
        why="no $b.expect"
    else
        want_rc=$(sed -n 's/^# *exit *//p' "$exp" | head -1); want_rc=${want_rc:-1}
        want_err=$(sed -n 's/^# *errors *//p' "$exp" | head -1)
        args=$(sed -n 's/^# *args *//p' "$exp" | head -1)
        note=$(sed -n 's/^# *mismatch: *//p' "$exp" | head -1)
        d="work/$b"
        rm -rf "$d" && mkdir -p "$d" && cp "$mg" "$d/"
        # shellcheck disable=SC2086
        (cd "$d" && exec $limit "$mgc" $args "$b.mg") >"work/$b.out" 2>"work/$b.err"
        rc=$?
        grep -aE "$pat" "work/$b.err" >"work/$b.diag"
        grep -v '^#' "$exp" >"work/$b.want"
        if [ "$rc" -ne "$want_rc" ]; then
            why="exit status $rc, expected $want_rc"
        elif [ -s "work/$b.want" ] && [ "$(head -1 "work/$b.diag")" != "$(head -1 "work/$b.want")" ]; then
            why="first diagnostic is not the expected one"
        elif ! awk 'NR == FNR { w[++nw] = $0; next } i < nw && $0 == w[i + 1] { i++ } END { exit i < nw }' \
                "work/$b.want" "work/$b.diag"; then
            why="the expected diagnostics do not all appear, in this order"
        elif [ -n "$want_err" ] && [ "$(grep -c ': error: ' "work/$b.diag")" -ne "$want_err" ]; then
            why="$(grep -c ': error: ' "work/$b.diag") errors, expected $want_err"
        elif [ -s "work/$b.out" ]; then
            why="output on stdout"
        else
            # every diagnostic: the source line it names, then a caret line under its column
            why=$(awk -v pat="$pat" '
                NR == FNR { src[FNR] = $0; sub(/\r$/, "", src[FNR]); next }
                state == 1 {
                    if (src[line] ~ /^[\t -~]*$/ && $0 != src[line]) { print "line " FNR " of stderr is not line " line " of the script"; bad = 1; exit }
                    state = 2; next
                }
                state == 2 {
                    if ($0 !~ /^[\t ]*\^+[\t ]*$/) { print "no caret line after the source line (stderr line " FNR ")"; bad = 1; exit }
                    if (index($0, "^") != col) { print "the caret is at column " index($0, "^") ", the diagnostic says " col; bad = 1; exit }
                    state = 0
                }
                $0 ~ pat {
                    split($0, f, ":"); line = f[2] + 0; col = f[3] + 0; state = 1
                }
                END { if (!bad && state) print "diagnostic at the end of stderr without its source and caret lines" }
            ' "$mg" "work/$b.err")
            if [ -z "$why" ] && [ "$rc" -ne 0 ]; then
                left=$(cd "$d" && ls -A | grep -vx "$b.mg")
                [ -n "$left" ] && why="files left after a failed run: $(echo $left)"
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
            sed 's/^/     want | /' "work/$b.want"
            sed 's/^/     got  | /' "work/$b.diag" | head -8
        fi
    fi
done
echo "errors: $n cases, $pass passed, $fail failed ($known of them known mismatches with language.md)"
[ "$n" -ge 40 ] || { echo "fewer than 40 cases"; exit 1; }
[ $fail -eq 0 ]
