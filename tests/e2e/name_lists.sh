#!/bin/sh
# tests/e2e/name_lists.sh - the names of the statements, commands and functions live in one
# table, base/command_list.h (docs/design.md, "The command table"), whose vocabulary (kinds,
# receivers, flags) is base/commands.h: no other source file of the compiler holds a list or a
# chain of them.  The names are those `mgc --commands` lists (its
# first column); the sources are those of every stage that reads a script (base/, parser/, sym/,
# units/, mech/, eval/, main.c), less the table itself.  codegen/ and runtime/ are not read:
# they write C, MATLAB and Python, whose identifiers (sin, exp, min) are names of those
# languages, not of the script's.  A violation is
#   * a comparison with a command name: a string literal equal to one (case ignored) among the
#     arguments of name_eq, strcmp, strcasecmp, strncmp, strncasecmp, strstr or cmd_has_word;
#   * a list: two or more different such literals in one brace initializer (`= { ... }`), in one #define
#     (with its continuation lines), or in the argument lists of upper-case macro calls that
#     start lines (X-macro rows, as sym/fn_list.h was);
#   * in a flex file, an alternation of two or more command names in a pattern (Help|Plot).
# Messages may name commands ("Animate expects ..."); so may a call of a command that eval
# builds (`call->text = "SolveDt"`): neither is a comparison or a list.
set -u
. "$(dirname "$0")/lib/common.sh"
"$mgc" --commands >commands.txt || { echo "mgc --commands failed"; exit 1; }
cut -f1 commands.txt | sort -u >names.txt
[ "$(wc -l <names.txt)" -ge 50 ] || { echo "mgc --commands lists only $(wc -l <names.txt) names"; exit 1; }
files=$(cd "$top" && ls base/*.[ch] parser/*.[chly] sym/*.[ch] units/*.[ch] mech/*.[ch] eval/*.[ch] main.c 2>/dev/null |
        grep -vx -e 'base/command_list.h' -e 'base/commands.h')
[ -n "$files" ] || { echo "no sources found under $top"; exit 1; }
here=$(pwd)
(cd "$top" && awk '
function lc(s) { return tolower(s) }
# the file as one string: comments blanked (newlines kept), literals kept; the literals are
# recorded with their offsets, and `blank` is the code with the literals blanked too
function scan(   i, c, n, st, ls, k, ln, L, cl, bl, base) {
    # line by line (one string grown per line, not per character)
    nl0 = split(src, L, "\n"); code = ""; blank = ""; nlit = 0; st = 0; base = 0
    for (ln = 1; ln <= nl0; ln++) {
        s = L[ln]; n = length(s); cl = ""; bl = ""
        if (st == 3) st = 0
        for (i = 1; i <= n; i++) {
            c = substr(s, i, 1)
            if (st == 0) {
                if (c == "/" && substr(s, i + 1, 1) == "*") { st = 2; cl = cl "  "; bl = bl "  "; i++; continue }
                if (c == "/" && substr(s, i + 1, 1) == "/" && !flex) { st = 3; cl = cl "  "; bl = bl "  "; i++; continue }
                if (c == "\"") { st = 1; ls = base + i; cl = cl c; bl = bl c; continue }
                if (c == q && (substr(s, i + 2, 1) == q || (substr(s, i + 1, 1) == "\\" && substr(s, i + 3, 1) == q))) {
                    k = substr(s, i + 1, 1) == "\\" ? 4 : 3
                    cl = cl substr(s, i, k); bl = bl sprintf("%" k "s", ""); i += k - 1; continue
                }
                cl = cl c; bl = bl c; continue
            }
            if (st == 1) {
                if (c == "\\") { cl = cl substr(s, i, 2); bl = bl "  "; i++; continue }
                cl = cl c; bl = bl (c == "\"" ? c : " ")
                if (c == "\"") { st = 0; nlit++; lstart[nlit] = ls; lend[nlit] = base + i; ltext[nlit] = substr(src, ls + 1, base + i - ls - 1) }
                continue
            }
            if (st == 2) {
                if (c == "*" && substr(s, i + 1, 1) == "/") { st = 0; cl = cl "  "; bl = bl "  "; i++; continue }
                cl = cl " "; bl = bl " "; continue
            }
            cl = cl " "; bl = bl " "
        }
        if (st == 1) st = 0
        code = code cl "\n"; blank = blank bl "\n"; base += n + 1
    }
}
function lineof(off,   s) { s = substr(src, 1, off); return gsub(/\n/, "", s) + 1 }
function report(off, msg) { print file ":" lineof(off) ": " msg; bad = 1 }
# the offset of the bracket that closes the one at off (open, close: the bracket characters)
function closing(off, op, cp,   d, i, c, n) {
    n = length(blank); d = 0
    for (i = off; i <= n; i++) {
        c = substr(blank, i, 1)
        if (c == op) d++
        else if (c == cp && --d == 0) return i
    }
    return n
}
# the command-name literals between offsets a and b, as "'X', 'Y'"; their number in nfound,
# the number of different names in ndistinct
function names_in(a, b,   j, out, seen) {
    nfound = 0; ndistinct = 0; out = ""; split("", seen)
    for (j = 1; j <= nlit; j++)
        if (lstart[j] >= a && lend[j] <= b && (lc(ltext[j]) in cmd)) {
            nfound++; out = out (nfound > 1 ? ", " : "") q ltext[j] q
            if (!(lc(ltext[j]) in seen)) { seen[lc(ltext[j])] = 1; ndistinct++ }
        }
    return out
}
function check_file(   rest, off, m, p, e, found, line, lines, nl, i, j, start, macro_n, macro_names, macro_seen, t, w, nw, k, cnt, out) {
    scan()
    # comparisons
    rest = blank; off = 0
    while (match(rest, /(name_eq|strcmp|strcasecmp|strncmp|strncasecmp|strstr|cmd_has_word)[ \t\n]*\(/)) {
        p = off + RSTART + RLENGTH - 1; e = closing(p, "(", ")")
        found = names_in(p, e)
        if (nfound) report(p, "comparison with the command name " found)
        off += RSTART + RLENGTH - 1; rest = substr(blank, off + 1)
    }
    # brace initializers
    rest = blank; off = 0
    while (match(rest, /=[ \t\n]*\{/)) {
        p = off + RSTART + RLENGTH - 1; e = closing(p, "{", "}")
        found = names_in(p, e)
        if (ndistinct >= 2) report(p, "a list of command names in an initializer: " found)
        off = e; rest = substr(blank, off + 1)
    }
    # #define bodies, and rows of upper-case macro calls
    nl = split(blank, lines, "\n"); start = 1; macro_n = 0; macro_names = ""; split("", macro_seen)
    for (i = 1; i <= nl; i++) {
        line = lines[i]
        if (line ~ /^[ \t]*#[ \t]*define/) {
            e = start + length(line)
            for (k = i; lines[k] ~ /\\[ \t]*$/ && k < nl; k++) e += length(lines[k + 1]) + 1
            found = names_in(start, e)
            if (ndistinct >= 2) report(start, "a list of command names in a #define: " found)
        } else if (line ~ /^[ \t]*[A-Z][A-Z0-9_]*[ \t]*\(/) {
            e = start + length(line)
            found = names_in(start, e)
            for (j = 1; j <= nlit; j++)
                if (lstart[j] >= start && lend[j] <= e && (lc(ltext[j]) in cmd) && !(lc(ltext[j]) in macro_seen)) {
                    macro_seen[lc(ltext[j])] = 1; macro_n++
                    macro_names = macro_names (macro_names == "" ? "" : ", ") q ltext[j] q
                    if (!macro_off) macro_off = start
                }
        }
        start += length(line) + 1
    }
    if (macro_n >= 2) report(macro_off, "rows of command names in macro calls: " macro_names)
    # flex patterns: Help|Plot
    if (flex) {
        nl = split(code, lines, "\n"); start = 1
        for (i = 1; i <= nl; i++) {
            t = lines[i]
            while (match(t, /[A-Za-z]+(\|[A-Za-z]+)+/)) {
                nw = split(substr(t, RSTART, RLENGTH), w, "|"); cnt = 0; out = ""
                for (k = 1; k <= nw; k++) if (lc(w[k]) in cmd) { cnt++; out = out (cnt > 1 ? ", " : "") q w[k] q }
                if (cnt >= 2) report(start, "an alternation of command names in a pattern: " out)
                t = substr(t, RSTART + RLENGTH)
            }
            start += length(lines[i]) + 1
        }
    }
}
BEGIN { q = sprintf("%c", 39) }
FNR == 1 && NR != FNR && file != "" { check_file() }
NR == FNR { cmd[lc($0)] = 1; next }
FNR == 1 { file = FILENAME; src = ""; flex = FILENAME ~ /\.l$/; macro_off = 0 }
{ src = src $0 "\n" }
END { if (file != "") check_file(); exit bad }
' "$here/names.txt" $files) >violations.txt
rc=$?
if [ $rc -ne 0 ]; then
    echo "names of commands outside base/command_list.h:"
    cat violations.txt
    exit 1
fi
echo "name_lists: $(wc -l <names.txt) names, $(echo "$files" | wc -w) files, no list or chain outside the table"
