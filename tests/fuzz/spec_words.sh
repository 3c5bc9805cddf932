#!/bin/sh
# tests/fuzz/spec_words.sh - the statements, commands and functions of language.md's tables.
#
#   spec_words.sh SPEC list            every word: section, tag (CORE/LATER), kind, word
#   spec_words.sh SPEC coverage DIR    which of them the seed scripts in DIR use (tests/fuzz/corpus.sh)
#   spec_words.sh SPEC dict [DICT]     libFuzzer dictionary entries for the words DICT lacks
#
# The words come from the first column of the tables whose header is Statement, Form, Call,
# Command or Function (sections 1 to 11): of each `code` span, a method's name (`B.RotateX( A, q )`
# gives RotateX), else its leading name (`NewtonianFrame N`, `Dt( expr )`); in the function
# table every name of the span (`sin cos tan`). Then the commands the text names outside the
# tables: a capitalised `Name(` in a code span or block (GetDynamicsKane, SolveSetInput), and a
# statement keyword that starts a line of a code block (Input, Output, ODE). A word is covered
# when a seed uses it outside comments, as a whole word, case ignored (statement keywords) or
# followed by `(` (calls). (awk; it was a Python script: tests are C and shell.)
set -u
[ $# -ge 2 ] || { sed -n '2,6p' "$0" >&2; exit 2; }
spec=$1 mode=$2
[ -f "$spec" ] || { echo "spec_words.sh: no $spec" >&2; exit 2; }

# words SPEC: one line per word, in the order of the document, each word once (case ignored):
# section TAB tag TAB kind TAB word
words() {
    awk '
    function isdigit(c) { return c ~ /^[0-9]$/ }
    function isletter(c) { return c ~ /^[A-Za-z]$/ }
    function isalnum(c) { return c ~ /^[A-Za-z0-9]$/ }
    function isident(c) { return c ~ /^[A-Za-z0-9_]$/ }
    function isspace(c) { return c ~ /^[ \t\n\r\f\v]$/ }
    function trim(s) { sub(/^[ \t\n\r\f\v]+/, "", s); sub(/[ \t\n\r\f\v]+$/, "", s); return s }
    # the section number of a heading line (Python: #+\s+(\d+(?:\.\d+)*)\.?\s), or ""
    function heading(line,    s, num) {
        if (line !~ /^#+[ \t\n\r\f\v]+[0-9]/)
            return ""
        s = line; sub(/^#+[ \t\n\r\f\v]+/, "", s)
        match(s, /^[0-9]+(\.[0-9]+)*/)
        num = substr(s, 1, RLENGTH); s = substr(s, RLENGTH + 1)
        # "1.2." then no blank: the number backs off to where ".?" and a blank follow
        while (s !~ /^\.?[ \t\n\r\f\v]/) {
            if (num !~ /\./)
                return ""
            s = substr(num, match(num, /\.[0-9]+$/)) s
            num = substr(num, 1, RSTART - 1)
        }
        return num
    }
    function skipped(sec) { return !isdigit(substr(sec, 1, 1)) || sec ~ /^0(\.|$)/ || sec ~ /^12/ }
    function add(sec, tag, kind, w) {
        if ((w in SKIP) || length(w) < 2 || (tolower(w) in seen))
            return
        seen[tolower(w)] = 1
        printf "%s\t%s\t%s\t%s\n", sec, tag, kind, w
    }
    # the backquoted spans of s into sp[1..n]
    function spans(s, sp,    n, i, j) {
        n = 0
        while ((i = index(s, "`")) > 0) {
            s = substr(s, i + 1)
            if ((j = index(s, "`")) == 0)
                break
            if (j == 1)
                continue                # an empty span: the second ` may open one
            sp[++n] = substr(s, 1, j - 1)
            s = substr(s, j + 1)
        }
        return n
    }
    # the first .Name( of s, or ""
    function method(s,    i, j, k, n, c) {
        n = length(s)
        for (i = 1; i <= n; i++) {
            if (substr(s, i, 1) != ".")
                continue
            for (j = i + 1; j <= n && isspace(substr(s, j, 1)); j++) ;
            if (!isletter(substr(s, j, 1)))
                continue
            for (k = j + 1; k <= n && isalnum(substr(s, k, 1)); k++) ;
            for (c = k; c <= n && isspace(substr(s, c, 1)); c++) ;
            if (substr(s, c, 1) == "(")
                return substr(s, j, k - j)
        }
        return ""
    }
    # w followed by blanks and ( somewhere in s
    function called(w, s,    i, j, off) {
        off = 0
        while ((i = index(substr(s, off + 1), w)) > 0) {
            for (j = off + i + length(w); isspace(substr(s, j, 1)); j++) ;
            if (substr(s, j, 1) == "(")
                return 1
            off += i
        }
        return 0
    }
    BEGIN {
        split("Statement Form Call Command Function", t, " "); for (i in t) TABLES[t[i]] = 1
        split("Input Output OutputPlot ODE Save Quit Animate Echo", t, " "); for (i in t) KEYWORDS[t[i]] = 1
        split("expr name x v a b eqs configuration then and also or the other two point forms synonyms " \
              "Roll Gear X P B D A Pivot Tip Ci Cj Ck System", t, " "); for (i in t) SKIP[t[i]] = 1
    }
    # the tables
    FNR == NR {
        h = heading($0 "\n")
        if (h != "") section = h
        if (substr($0, 1, 1) != "|") { header = ""; inhdr = 0; next }
        s = trim($0); sub(/^\|+/, "", s); sub(/\|+$/, "", s)
        nc = split(s, cells, "|")
        c0 = nc ? trim(cells[1]) : ""
        if (!inhdr) { header = c0; inhdr = 1; next }
        if (!(header in TABLES) || c0 ~ /^[-: ]*$/ || skipped(section))
            next
        tag = index($0, "LATER") ? "LATER" : "CORE"
        n = spans(c0, sp)
        for (k = 1; k <= n; k++) {
            span = sp[k]
            if (header == "Function") {
                m = length(span)
                for (i = 1; i <= m; i++)
                    if (isletter(substr(span, i, 1))) {
                        for (j = i + 1; j <= m && isident(substr(span, j, 1)); j++) ;
                        add(section, tag, "call", substr(span, i, j - i))
                        i = j - 1
                    }
                continue
            }
            w = method(span)
            if (w != "") { add(section, tag, "call", w); continue }
            st = trim(span)
            if (!isletter(substr(st, 1, 1)))
                continue
            for (j = 2; j <= length(st) && isident(substr(st, j, 1)); j++) ;
            rest = substr(st, j); sub(/^[ \t\n\r\f\v]+/, "", rest)
            add(section, tag, substr(rest, 1, 1) == "(" ? "call" : "word", substr(st, 1, j - 1))
        }
        next
    }
    # the text: Name( in code spans and blocks, statement keywords that start a line of a block
    FNR == 1 { section = ""; block = 0 }
    {
        h = heading($0 "\n")
        if (h != "") section = h
        if (substr($0, 1, 3) == "```") { block = !block; next }
        if (skipped(section))
            next
        if (block) { n = 1; sp[1] = $0 "\n" } else n = spans($0, sp)
        tag = index($0, "LATER") ? "LATER" : "CORE"
        for (k = 1; k <= n; k++) {
            span = sp[k]
            if ((p = index(span, "%")) > 0) span = substr(span, 1, p - 1)
            nf = 0
            m = length(span)
            for (i = 1; i <= m; i++) {
                c = substr(span, i, 1)
                if (c !~ /^[A-Z]$/ || (i > 1 && substr(span, i - 1, 1) ~ /^[A-Za-z0-9_>]$/))
                    continue
                for (j = i + 1; j <= m && isalnum(substr(span, j, 1)); j++) ;
                for (q = j; q <= m && isspace(substr(span, q, 1)); q++) ;
                if (substr(span, q, 1) == "(") { found[++nf] = substr(span, i, j - i); i = q }
                else i = j - 1
            }
            if (block && match(span, /^[ \t\n\r\f\v]*[A-Z][A-Za-z]*[ \t\n\r\f\v]/)) {
                w = substr(span, 1, RLENGTH - 1); sub(/^[ \t\n\r\f\v]*/, "", w)
                if (w in KEYWORDS) found[++nf] = w
            }
            for (f = 1; f <= nf; f++) {
                w = found[f]
                if ((w in SKIP) || length(w) < 2 || (tolower(w) in seen) || toupper(w) == w)
                    continue
                seen[tolower(w)] = 1
                printf "%s\t%s\t%s\t%s\n", section, tag, called(w, span) ? "call" : "word", w
            }
        }
    }' "$spec" "$spec"
}

case $mode in
list)
    words | awk -F'\t' '{ printf "%-6s %-5s %-4s %s\n", $1, $2, $3, $4 }' ;;
coverage)
    [ $# -ge 3 ] || { echo "spec_words.sh: coverage needs a directory" >&2; exit 2; }
    dir=$3
    files=$(ls "$dir" | LC_ALL=C sort)
    # the seeds, comments stripped, lower case
    words | awk -F'\t' -v dir="$dir" -v files="$files" '
    function isid(c) { return c ~ /^[a-z0-9_]$/ }
    function isspace(c) { return c ~ /^[ \t\n\r\f\v]$/ }
    # w (lower case) in t as a whole word (call: followed by blanks and "(")
    function uses(t, w, call,    off, i, s, e, j) {
        off = 0
        while ((i = index(substr(t, off + 1), w)) > 0) {
            s = off + i; e = s + length(w)
            off = s
            if (s > 1 && isid(substr(t, s - 1, 1)))
                continue
            if (call) {
                for (j = e; isspace(substr(t, j, 1)); j++) ;
                if (substr(t, j, 1) == "(") return 1
            } else if (!isid(substr(t, e, 1)))
                return 1
        }
        return 0
    }
    BEGIN {
        nfiles = split(files, name, "\n")
        for (f = 1; f <= nfiles; f++) {
            # a NUL (a binary mutant) is a character that is not part of a name, as in Python
            cmd = "tr '"'"'\\000'"'"' '"'"'\\001'"'"' < '"'"'" dir "/" name[f] "'"'"'"; t = ""
            while ((cmd | getline line) > 0) {
                sub(/%.*/, "", line)
                t = t tolower(line) "\n"
            }
            close(cmd)
            text[f] = t
        }
    }
    {
        sec = $1; tag = $2; kind = $3; w = $4
        c = 0
        for (f = 1; f <= nfiles; f++)
            c += uses(text[f], tolower(w), kind == "call")
        all[tag]++
        if (c) cov[tag]++
        else missing = missing (missing == "" ? "" : ", ") sec " " w (tag == "LATER" ? " (LATER)" : "")
        printf "%-6s %-5s %-32s %4d seeds%s\n", sec, tag, w (kind == "call" ? "(" : ""), c, c ? "" : "   <- not covered"
    }
    END {
        printf "coverage: %d of %d CORE words of language.md'"'"'s tables in %d seeds, %d of %d LATER\n",
               cov["CORE"], all["CORE"], nfiles, cov["LATER"], all["LATER"]
        if (missing != "") print "not covered: " missing
    }' ;;
dict)
    have=${3:-/dev/null}
    words | awk -F'\t' -v have="$have" '
    BEGIN {
        while ((getline line < have) > 0)
            if (match(line, /^[ \t]*".*"[ \t]*$/)) {
                sub(/^[ \t]*"/, "", line); sub(/"[ \t]*$/, "", line)
                got[line] = 1
            }
    }
    {
        e = $3 == "call" ? $4 "(" : $4
        if (!(e in got)) { printf "\"%s\"\n", e; got[e] = 1 }
    }' ;;
*)
    sed -n '2,6p' "$0" >&2; exit 2 ;;
esac
