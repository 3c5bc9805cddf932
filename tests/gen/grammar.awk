# tests/gen/grammar.awk - the productions of parser/grammar.y, without their actions, for
# tests/gen/mggen (its -g file):
#   awk -f tests/gen/grammar.awk parser/grammar.y > build/gen/grammar.txt
# `token NAME` for each token of the declarations, then one line per rule, `rule NAME`, and one
# line per alternative, `alt SYM SYM ...` (`alt` alone: %empty).  Symbols are nonterminals,
# token names (NUM, NAME, ...) and character literals as written ('(').  %prec and its operand,
# comments and the code in braces are dropped.  The rules are the text between the first and
# the second line that starts with `%%`.
BEGIN { part = 0; text = "" }
part == 0 && /^%token/ {
    for (i = 2; i <= NF; i++) if ($i ~ /^[A-Z][A-Z0-9_]*$/) print "token " $i
}
/^%%/ { part++; next }
part == 1 { text = text $0 "\n" }

function emit(t) { ntok++; tok[ntok] = t }

END {
    # 1. the symbols of the rules section: identifiers, 'c' literals, ':', '|', ';'
    n = length(text); ntok = 0; depth = 0
    for (i = 1; i <= n; i++) {
        c = substr(text, i, 1)
        if (c == "/" && substr(text, i + 1, 1) == "*") {           # a comment
            e = index(substr(text, i + 2), "*/"); i = i + 2 + e; continue
        }
        if (c == "/" && substr(text, i + 1, 1) == "/") {           # a line comment
            e = index(substr(text, i), "\n"); i = i + e - 1; continue
        }
        if (c == "{") {                                           # an action: skip it whole
            depth = 1
            for (i++; i <= n && depth > 0; i++) {
                d = substr(text, i, 1)
                if (d == "{") depth++
                else if (d == "}") depth--
                else if (d == "'" || d == "\"") {
                    for (i++; i <= n && substr(text, i, 1) != d; i++) if (substr(text, i, 1) == "\\") i++
                } else if (d == "/" && substr(text, i + 1, 1) == "*") {
                    e = index(substr(text, i + 2), "*/"); i = i + 2 + e - 1
                }
            }
            i--; continue
        }
        if (c == "'") { e = index(substr(text, i + 1), "'"); emit(substr(text, i, e + 1)); i = i + e; continue }
        if (c == ":" || c == "|" || c == ";") { emit(c); continue }
        if (c ~ /[A-Za-z_%]/) {
            j = i
            while (j <= n && substr(text, j + 1, 1) ~ /[A-Za-z_0-9]/) j++
            emit(substr(text, i, j - i + 1)); i = j; continue
        }
    }
    # 2. the rules: NAME ':' alt { '|' alt } [';']
    rule = ""; inalt = 0
    for (k = 1; k <= ntok; k++) {
        t = tok[k]
        if (tok[k + 1] == ":" && t ~ /^[a-z_][a-z_0-9]*$/) {
            if (inalt) print "alt" alt
            rule = t; print "rule " rule; alt = ""; inalt = 1; k++; continue
        }
        if (t == "|") { print "alt" alt; alt = ""; continue }
        if (t == ";") { if (inalt) print "alt" alt; alt = ""; inalt = 0; continue }
        if (t == "%empty") continue
        if (t == "%prec") { k++; continue }
        alt = alt " " t
    }
    if (inalt) print "alt" alt
}
