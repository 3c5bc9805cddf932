#!/bin/sh
# tables_agree.sh REF OTHER [TIGHT [ABSERROR]] - do two NAME.k tables agree (language.md 10.6)?
#
# The same five header lines, the same number of rows, the same print times (a column named
# t is compared as printed), and every value within the allowed deviation of its column:
# 1e-5 of the column's largest magnitude, or, where the script's own tolerances leave the C
# program less accurate than that (a chaotic double pendulum, a drift column that is nothing
# but integration error), 10 times the C program's own error, measured as its difference
# from TIGHT: the same C program run with relError and absError 1000 times smaller, and
# never less than 100 times ABSERROR (an explicit method on a stiff system, stiff_spring.mg,
# leaves noise of some absError where the C program's BDF leaves less).
# Prints "ok ..." or "FAIL ..." and exits 0 or 1. (awk; it was a Python script: tests are C
# and shell.)
[ $# -ge 2 ] || { sed -n '2p' "$0" >&2; exit 2; }
ref=$1 oth=$2 tight=${3:-} abserr=${4:-0}
for f in "$ref" "$oth" ${tight:+"$tight"}; do
    [ -r "$f" ] || { echo "FAIL cannot read $f"; exit 1; }
done
awk -v abserr="$abserr" -v havetight="${tight:+1}" '
function abs(x) { return x < 0 ? -x : x }
# file k (1 REF, 2 OTHER, 3 TIGHT): the first five lines h[k, 1..5] (nh[k] of them), the rows
# that are not blank r[k, i, j] (nr[k] of them, nc[k, i] fields each)
function load(k, path,    line, n, f, j, nf) {
    n = 0
    while ((getline line < path) > 0) {
        if (++n <= 5) { h[k, n] = line; nh[k] = n; continue }
        nf = split(line, f, " ")
        if (nf == 0) continue
        nr[k]++; nc[k, nr[k]] = nf
        for (j = 1; j <= nf; j++) r[k, nr[k], j] = f[j]
    }
    close(path)
}
BEGIN {
    load(1, ARGV[1]); load(2, ARGV[2])
    if (havetight) load(3, ARGV[3])
    bad = ""
    same = nh[1] == nh[2]
    for (i = 1; same && i <= nh[1]; i++)
        same = h[1, i] == h[2, i]
    if (!same)
        bad = "header lines differ"
    if (nr[1] != nr[2])
        bad = bad (bad == "" ? "" : "; ") sprintf("%d rows against %d", nr[1], nr[2])
    nn = split(substr(h[1, 3], 2), names, " ")
    worst = 0
    if (bad == "" && nr[1] > 0) {
        for (j = 1; j <= nc[1, 1]; j++) {
            big = 0
            for (i = 1; i <= nr[1]; i++)
                if (abs(r[1, i, j] + 0) > big) big = abs(r[1, i, j] + 0)
            if (big == 0) big = 1
            allowed = 1e-5 * big
            if (havetight && nr[3] == nr[1]) {
                own = 0
                for (i = 1; i <= nr[1]; i++)
                    if (abs(r[1, i, j] - r[3, i, j]) > own) own = abs(r[1, i, j] - r[3, i, j])
                if (10 * own > allowed) allowed = 10 * own
            }
            if (100 * abserr > allowed) allowed = 100 * abserr
            dev = 0
            for (i = 1; i <= nr[1]; i++)
                if (abs(r[1, i, j] - r[2, i, j]) > dev) dev = abs(r[1, i, j] - r[2, i, j])
            if (dev / big > worst) worst = dev / big
            name = j <= nn ? names[j] : j
            if (dev > allowed)
                bad = bad (bad == "" ? "" : "; ") sprintf("column %s: %.2e of its largest (allowed %.2e)", name, dev / big, allowed / big)
            if (name == "t") {
                differ = 0
                for (i = 1; i <= nr[1]; i++)
                    if (r[1, i, j] "" != r[2, i, j] "") differ = 1
                if (differ)
                    bad = bad (bad == "" ? "" : "; ") "print times differ"
            }
        }
    }
    if (bad != "") { print "FAIL " bad; exit 1 }
    printf "ok (largest deviation %.1e of a column'"'"'s largest value)\n", worst
    exit 0
}' "$ref" "$oth" ${tight:+"$tight"}
