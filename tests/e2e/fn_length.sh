#!/bin/sh
# No function of mgc's own C is longer than 150 lines, except a kind switch (issue 22, item 5).
#
# What is read: mgc's and libmgrt's own C, that is every file git tracks ending in .c or .h
# (base/ parser/ sym/ units/ mech/ eval/ codegen/ runtime/ numeric/ main.c, and any directory
# added later), and the C of parser/lexer.l and parser/grammar.y (their lines outside the rules
# section, between the first and the second line "%%").  Not tests/ and bench/ (programs that
# test and measure mgc), nor generated/ (mgc's output), nor build/ (flex's and bison's output,
# which git does not track).
#
# A function is found by its braces, not by the layout: comments, string and character
# literals and preprocessor lines are blanked first; then a "{" at file level whose last
# non-blank character before it (since the previous file-level ";" or "}") is ")" opens a
# function's body -- a struct, enum or initializer has a name or "=" there -- and the "}" that
# matches it closes it.  A file whose braces do not balance fails the test.  (The code style
# puts a multi-line function's "{" and "}" alone at column 0, and some functions on one line;
# the count of multi-line functions laid out otherwise is printed, and does not matter.)
#
# Its length: the lines from its opening "{" to its closing "}", both counted.
#
# A kind switch: a function whose body is one switch over a kind, precisely:
#   (a) the body holds a statement "switch (...)" at its outermost level whose controlling
#       expression contains the word "kind", "op" or "fn", or a word ending in "kind"
#       (e->kind, s->kind, e->u.fn.fn, k->op);
#   (b) the body's lines outside that switch (from the line of "switch" to its closing "}")
#       are at most 15, the two brace lines not counted;
#   (c) no case of it (from one "case"/"default" label of the switch to the next label or to
#       its end) is longer than 60 lines.
# Such a function may be of any length: each case is one kind's rule, and splitting the
# switch would only scatter them.
#
# ALLOW: functions of eval/ that may be longer, as "eval:NAME" (NAME in any file of eval/): empty
# since eval/ was refactored into layers (issue 22, item 2), and to stay so.  Only eval/ functions
# may stand in it, and an entry that is no longer too long is an error, so that the list cannot
# go stale.
#
# First the checker is run on a planted tree (one function too long, one kind switch, one
# switch with a case too long, a long initializer, braces in strings and comments), where it
# must find exactly what was planted: a checker that finds nothing cannot pass.
set -u
top=${MGC_TOP:-$(cd "$(dirname "$0")/../.." && pwd)}
MAX=150                 # FNLEN_MAX=N: list the functions over N lines instead (a look, not the test)
ALLOW=""

# fnlen LIMIT FILE...: the report on FILEs (paths relative to the current directory); exit 1
# when some function is longer than LIMIT, an ALLOW entry is not used, or a file does not balance
fnlen() {
    lim=$1; shift
    # shellcheck disable=SC2016
    awk -v max="$lim" -v allow="$ALLOW" '
# the line with comments, string and character literals blanked (incom: in a comment)
function clean(s,    out, i, c, n, q) {
    out = ""; n = length(s); i = 1
    while (i <= n) {
        c = substr(s, i, 1)
        if (incom) {
            if (c == "*" && substr(s, i + 1, 1) == "/") { incom = 0; out = out "  "; i += 2; continue }
            out = out " "; i++; continue
        }
        if (c == "/" && substr(s, i + 1, 1) == "*") { incom = 1; out = out "  "; i += 2; continue }
        if (c == "/" && substr(s, i + 1, 1) == "/") break
        if (c == "\"" || c == "\047") {
            q = c; out = out q; i++
            while (i <= n) {
                c = substr(s, i, 1)
                if (c == "\\") { out = out "  "; i += 2; continue }
                if (c == q) break
                out = out " "; i++
            }
            out = out q; i++; continue
        }
        out = out c; i++
    }
    return out
}
function decl_name(d,    s) {
    s = d; sub(/\(.*/, "", s); sub(/[ \t*]+$/, "", s); sub(/.*[ \t*]/, "", s)
    return s
}
function report_fn(    len, body, key, dir) {
    len = fend - fstart + 1
    nfn++
    if (fend == fstart) n1++
    else if (!fstart_ok || !fend_ok) nstyle++
    if (len <= max) return
    body = len - 2
    if (best_sw >= 0 && body - best_sw <= 15 && best_case <= 60) {
        printf "kind switch %s:%d: %s: %d lines (the switch %d, %d outside it, its longest case %d)\n", FILENAME, fstart, fname, len, best_sw, body - best_sw, best_case
        nks++
        return
    }
    dir = FILENAME; sub(/\/.*/, "", dir)
    key = dir ":" fname
    if (key in allowed) { printf "allowed   %s:%d: %s: %d lines\n", FILENAME, fstart, fname, len; used[key] = 1; return }
    printf "TOO LONG  %s:%d: %s: %d lines (limit %d)\n", FILENAME, fstart, fname, len, max
    bad++
}
function end_file() {
    if (F0 != "" && (depth != 0 || incom)) { printf "FAIL %s: its braces or comments do not balance: the test cannot read it\n", F0; bad++ }
    F0 = ""
}
BEGIN {
    n = split(allow, a, "\n")
    for (i = 1; i <= n; i++) if (a[i] != "") {
        allowed[a[i]] = 1
        if (a[i] !~ /^eval:[A-Za-z_][A-Za-z0-9_]*$/) { printf "ALLOW %s: only eval/ functions, as eval:NAME, may be allowed\n", a[i]; bad++ }
    }
}
FNR == 1 {
    end_file()
    depth = 0; incom = 0; inpp = 0; infn = 0; decl = ""; last = ""; pctblock = 0
    section = (FILENAME ~ /\.(l|y)$/) ? 0 : -1; nfiles++
}
{
    raw = $0; F0 = FILENAME
    if (section >= 0 && raw ~ /^%%/) { section++; next }
    if (section == 1) next                          # the rules of flex and bison: no functions
    if (section >= 0 && raw ~ /^%/) { if (raw ~ /\{[ \t]*$/) pctblock++; next }   # %{ %} %code {
    if (inpp) { inpp = (raw ~ /\\$/); next }
    line = clean(raw)
    if (line ~ /^[ \t]*#/) { inpp = (raw ~ /\\$/); next }
    n = length(line)
    for (i = 1; i <= n; i++) {
        c = substr(line, i, 1)
        if (c == "{") {
            if (depth == 0 && last == ")") {
                infn = 1; fstart = FNR; fname = decl_name(decl); best_sw = -1; best_case = 0
                fstart_ok = (raw ~ /^\{[ \t]*$/); pending = 0; sw_open = 0
            } else if (infn && depth == 1 && pending) {
                sw_open = 1; sw_line = pending_line; last_label = 0; longest = 0; pending = 0
                sw_kind = (pending_expr ~ /(^|[^A-Za-z0-9_])(kind|op|fn)([^A-Za-z0-9_]|$)|kind([^A-Za-z0-9_]|$)/)
            }
            depth++; last = "{"
            continue
        }
        if (c == "}") {
            if (depth == 0 && pctblock > 0) { pctblock--; continue }
            depth--
            if (infn && depth == 1 && sw_open) {
                sw_open = 0
                if (last_label && FNR - last_label > longest) longest = FNR - last_label
                if (sw_kind && FNR - sw_line + 1 > best_sw) { best_sw = FNR - sw_line + 1; best_case = longest }
            }
            if (infn && depth == 0) {
                infn = 0; fend = FNR; fend_ok = (raw ~ /^\}/) && (substr(line, 2) !~ /[{}]/)
                report_fn()
            }
            if (depth == 0) { decl = ""; last = "}" }
            continue
        }
        if (depth == 0) {
            if (c == ";") { decl = ""; last = ";"; continue }
            decl = decl c
            if (c !~ /[ \t]/) last = c
            continue
        }
        if (infn && c ~ /[A-Za-z_]/ && (i == 1 || substr(line, i - 1, 1) !~ /[A-Za-z0-9_]/)) {
            w = substr(line, i); match(w, /^[A-Za-z_][A-Za-z0-9_]*/); w = substr(w, 1, RLENGTH)
            if (depth == 1 && w == "switch") { pending = 1; pending_line = FNR; pending_expr = substr(line, i + 6) }
            else if (depth == 2 && sw_open && (w == "case" || w == "default")) {
                if (last_label && FNR - last_label > longest) longest = FNR - last_label
                last_label = FNR
            }
            i += RLENGTH - 1
        }
    }
    if (depth == 0) decl = decl " "
}
END {
    end_file()
    for (k in allowed) if (!(k in used)) { printf "ALLOW %s: no longer too long (or gone): remove it from the list\n", k; bad++ }
    printf "%d functions in %d files (%d of one line, %d multi-line ones not laid out with { and } alone at column 0); %d kind switches over %d lines\n", nfn, nfiles, n1, nstyle, nks, max
    exit bad > 0
}
' "$@"
}

# ---- the checker on a planted tree ----
plant=$(mktemp -d "${TMPDIR:-/tmp}/fn_length.XXXXXX") || exit 2
trap 'rm -rf "$plant"' EXIT
mkdir -p "$plant/mech" && cd "$plant" || exit 2
lines() { i=0; while [ $i -lt "$1" ]; do echo "    x += $i; /* { */"; i=$((i + 1)); done; }
cases() { i=0; while [ $i -lt "$1" ]; do printf '    case K%d:\n        return "}%d";\n' $i $i; i=$((i + 1)); done; }
{
    echo 'static const int table[] = {'; lines 200 | sed 's/x += \([0-9]*\);.*/\1,/'; echo '};'
    echo 'int too_long(int x)'; echo '{'; lines 149; echo '    return x;'; echo '}'
    echo 'int just_right(int x)'; echo '{'; lines 147; echo '    return x;'; echo '}'
    echo 'static int one(void) { return 1; }'
    echo 'const char *kind_name(const Ex *e)'; echo '{'; echo '    switch (e->kind) {'; cases 80; echo '    }'
    echo '    return "?";'; echo '}'
    echo 'const char *mode_name(int mode)'; echo '{'; echo '    switch (mode) {'; cases 80; echo '    }'
    echo '    return "?";'; echo '}'
    echo 'const char *long_case(const Ex *e)'; echo '{'; echo '    switch (e->kind) {'; echo '    case 0:'; lines 70
    cases 50; echo '    }'; echo '    return "?";'; echo '}'
} > mech/planted.c
got=$(ALLOW="" fnlen 150 mech/planted.c)
prc=$?
echo "$got" | sed 's/^/planted: /'
expect() { echo "$got" | grep -q "$1" || { echo "FAIL: on the planted tree the checker did not say: $1"; exit 1; }; }
expect '^TOO LONG  mech/planted.c:204: too_long: 152 lines (limit 150)$'
expect '^kind switch mech/planted.c:509: kind_name: 165 lines (the switch 162, 1 outside it, its longest case 2)$'
expect '^TOO LONG  mech/planted.c:675: mode_name: 165 lines'
expect '^TOO LONG  mech/planted.c:841: long_case: 176 lines'
expect '^6 functions in 1 files (1 of one line, 0 multi-line'
[ "$(echo "$got" | grep -c '^TOO LONG\|^kind switch')" -eq 4 ] && [ $prc -eq 1 ] ||
    { echo "FAIL: on the planted tree the checker reported more than the 4 planted functions, or exited $prc, not 1"; exit 1; }

# ---- mgc's sources ----
if root=$(git -C "$top" rev-parse --show-toplevel 2>/dev/null) && cd "$root"; then
    files=$(git ls-files '*.c' '*.h' '*.l' '*.y' | grep -Ev '^(tests|bench|generated|build[^/]*)/')
else
    cd "$top" || exit 2
    files=$(find . \( -path ./tests -o -path ./bench -o -path ./generated -o -path './build*' -o -path ./.git \) -prune -o \
                 \( -name '*.[ch]' -o -name '*.[ly]' \) -type f -print | sed 's|^\./||' | LC_ALL=C sort)
fi
[ -n "$files" ] || { echo "FAIL: no C sources found under $top"; exit 1; }
# shellcheck disable=SC2086
fnlen "${FNLEN_MAX:-$MAX}" $files
rc=$?
[ $rc -eq 0 ] && echo "ok: no function over $MAX lines but kind switches (and the eval/ functions of ALLOW)" || echo "FAIL: see above"
exit $rc
