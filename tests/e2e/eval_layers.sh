#!/bin/sh
# tests/e2e/eval_layers.sh - eval/ is built in layers (docs/design.md, "eval/ in layers"): no
# file calls a file that calls it back, directly or through others, except lower.c and value.c,
# the one pair that recurses by design (a scalar expression is a value, a value's operands are
# expressions).  Read from the objects: `nm` says which file defines each global symbol and
# which files use it; a file uses another when it uses a symbol the other defines.  Every
# circle is printed with its symbols, and the layers (the files from the bottom up, each using
# only files below it) when there is none.
set -u
. "$(dirname "$0")/lib/common.sh"
objs=$(ls "$top"/build/eval/*.o 2>/dev/null)
[ -n "$objs" ] || { echo "eval/ is not built (no $top/build/eval/*.o)"; exit 77; }
command -v nm >/dev/null 2>&1 || { echo "no nm"; exit 77; }
for o in $objs; do
    f=$(basename "$o" .o)
    nm -g --defined-only "$o" | awk -v f="$f" 'NF >= 3 { print "D", f, $3 }'
    nm -u "$o" | awk -v f="$f" '{ print "U", f, $NF }'
done >symbols.txt
awk '
$1 == "D" { def[$3] = $2; file[$2] = 1; next }
$1 == "U" { file[$2] = 1; use[++nu] = $2 SUBSEP $3 }
function path(a, b,   q, h, t, x, y, seen, from, p) {    # a shortest use path a -> ... -> b
    split("", seen); split("", from); h = 1; t = 1; q[1] = a; seen[a] = 1
    while (h <= t) {
        x = q[h++]
        for (y in file)
            if ((x SUBSEP y) in edge && !(y in seen)) { seen[y] = 1; from[y] = x; q[++t] = y; if (y == b) h = t + 1 }
    }
    p = b; for (y = b; y != a; y = from[y]) p = from[y] " -> " p
    return p
}
END {
    for (i = 1; i <= nu; i++) {
        split(use[i], u, SUBSEP); f = u[1]; s = u[2]
        if (!(s in def) || def[s] == f) continue
        edge[f, def[s]] = 1
        if (!((f, def[s]) in why)) why[f, def[s]] = s; else if (length(why[f, def[s]]) < 60) why[f, def[s]] = why[f, def[s]] " " s
    }
    for (a in file) for (b in file) reach[a, b] = (a, b) in edge
    for (k in file) for (a in file) if (reach[a, k]) for (b in file) if (reach[k, b]) reach[a, b] = 1
    # the circles: the sets of files that reach each other (lower and value alone allowed)
    n = 0
    for (a in file) {
        if (a in done) continue
        members = a; cnt = 1
        for (b in file) if (b != a && reach[a, b] && reach[b, a]) { members = members " " b; cnt++; done[b] = 1 }
        done[a] = 1
        if (cnt < 2 || (cnt == 2 && (members == "lower value" || members == "value lower"))) continue
        n++
        print "circle of " cnt " files:" " " members
        split(members, m, " ")
        for (i = 1; i <= cnt; i++) for (j = 1; j <= cnt; j++)
            if ((m[i], m[j]) in edge && !((m[i] == "lower" && m[j] == "value") || (m[i] == "value" && m[j] == "lower")))
                print "   " m[i] " -> " m[j] ": " why[m[i], m[j]]
        print "   for example: " path(m[1], m[2]) " -> ... -> " m[1]
    }
    if (n) exit 1
    # the layers: a file goes one above the highest file it uses (lower and value as one)
    do {
        changed = 0
        for (a in file) {
            l = 0
            for (b in file) if ((a, b) in edge && !(a == "lower" && b == "value") && !(a == "value" && b == "lower") && level[b] + 1 > l) l = level[b] + 1
            if (level[a] != l) { level[a] = l; changed = 1 }
        }
    } while (changed)
    top_l = 0; for (a in file) if (level[a] > top_l) top_l = level[a]
    for (l = 0; l <= top_l; l++) { s = ""; for (a in file) if (level[a] == l) s = s " " a; if (s != "") print "layer " l ":" s }
}' symbols.txt >layers.txt
rc=$?
cat layers.txt
[ $rc -eq 0 ] || { echo "eval_layers: eval/ has a call circle other than lower/value"; exit 1; }
echo "eval_layers: $(echo "$objs" | wc -w) files, no call circle but lower/value"
