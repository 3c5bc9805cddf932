"""tables_agree.py REF OTHER [TIGHT [ABSERROR]] - do two NAME.k tables agree (language.md 10.6)?

The same five header lines, the same number of rows, the same print times (a column named
t is compared as printed), and every value within the allowed deviation of its column:
1e-5 of the column's largest magnitude, or, where the script's own tolerances leave the C
program less accurate than that (a chaotic double pendulum, a drift column that is nothing
but integration error), 10 times the C program's own error, measured as its difference
from TIGHT: the same C program run with relError and absError 1000 times smaller, and
never less than 100 times ABSERROR (an explicit method on a stiff system, stiff_spring.mg,
leaves noise of some absError where the C program's BDF leaves less).
Prints "ok ..." or "FAIL ..." and exits 0 or 1."""
import sys


def load(path):
    lines = open(path).read().split("\n")
    rows = [l.split() for l in lines[5:] if l.strip()]
    return lines[:5], rows


ref_h, ref = load(sys.argv[1])
oth_h, oth = load(sys.argv[2])
tight = load(sys.argv[3])[1] if len(sys.argv) > 3 else None
abs_error = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0
bad = []
if ref_h != oth_h:
    bad.append("header lines differ")
if len(ref) != len(oth):
    bad.append("%d rows against %d" % (len(ref), len(oth)))
names = ref_h[2][1:].split() if len(ref_h) > 2 else []
worst = 0.0
if not bad and ref:
    for j in range(len(ref[0])):
        a = [float(r[j]) for r in ref]
        b = [float(r[j]) for r in oth]
        big = max(abs(x) for x in a) or 1.0
        allowed = 1e-5 * big
        if tight and len(tight) == len(ref):
            own = max(abs(x - float(r[j])) for x, r in zip(a, tight))
            allowed = max(allowed, 10 * own)
        allowed = max(allowed, 100 * abs_error)
        dev = max(abs(x - y) for x, y in zip(a, b))
        worst = max(worst, dev / big)
        name = names[j] if j < len(names) else str(j + 1)
        if dev > allowed:
            bad.append("column %s: %.2e of its largest (allowed %.2e)" % (name, dev / big, allowed / big))
        if name == "t" and [r[j] for r in ref] != [r[j] for r in oth]:
            bad.append("print times differ")
if bad:
    print("FAIL " + "; ".join(bad))
    sys.exit(1)
print("ok (largest deviation %.1e of a column's largest value)" % worst)
