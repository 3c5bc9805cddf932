#!/bin/sh
# tier: slow
# tests/e2e/targets_record.sh - NAME.in (language.md 10.4) from the MATLAB/Octave and Python
# programs (10.6: the files of 10.4), byte for byte the C program's (animate.sh checks the C's
# against 10.4): with Animate always (inputs/rolling_disk_animate.mg), with 'record', true /
# --record only (rec.mg), and for inputs/fourbar.mg (two runs whose NAMEs hold a directory,
# below --out, LB overridden, the angles solved by SolveSetInput printed to 15 digits).
# Skipped when neither octave nor /usr/bin/python3 with numpy and scipy is installed.
set -u
. "$(dirname "$0")/lib/common.sh"
n=rolling_disk_animate
cp "$top/inputs/$n.mg" .
cat > rec.mg <<'EOF2'
Constant k = 4
Variable x''
x'' = -k*x
Input x = 10 cm, x' = 0 m/s, tFinal = 1
ODE() rec
EOF2
have_oct=0; command -v octave >/dev/null 2>&1 && have_oct=1
have_py=0; /usr/bin/python3 -c "import numpy, scipy" 2>/dev/null && have_py=1
[ $have_oct -eq 1 ] || [ $have_py -eq 1 ] || { echo "neither octave nor /usr/bin/python3 with numpy and scipy (make deps-targets)"; exit 77; }
# the C program's rec.in, with --record
"$mgc" rec.mg 2>/dev/null && ./rec -q --no-plot --record
check "C: --record writes rec.in" test -s rec.in
oct() { (cd "$1" && octave --no-gui --norc --eval "$2" >oct.txt 2>&1); }
same_in() {  # same_in DESCRIPTION C-FILE OTHER-FILE
    if [ -s "$2" ] && cmp -s "$2" "$3"; then echo "ok   $1"; else echo "FAIL $1"; diff "$2" "$3" | head -5; fail=1; fi
}
mkdir -p tgt && cd tgt || exit 1
for t in m py; do
    mkdir -p "$t" && cp "../$n.mg" "$t/" && cp ../rec.mg "$t/" && cp "$top/inputs/fourbar.mg" "$t/"
    (cd "$t" && for f in "$n" rec fourbar; do
        sed "s/^\(ODE(.*)  *[a-z_/]*\) *$/\1.$t/" "$f.mg" >x.mg && mv x.mg "$f.mg"; "$mgc" "$f.mg" 2>>mgc.err; done)
done
mkdir -p c && (cd c && "$mgc" "$top/inputs/fourbar.mg" 2>/dev/null && ./fourbar -q --no-plot --record --out res --set "LB=0.36 m" &&
    "$mgc" "../../$n.mg" 2>/dev/null && ./$n -q --no-plot)
if [ $have_py -eq 1 ]; then
    (cd py && /usr/bin/python3 "$n.py" -q --no-plot && /usr/bin/python3 rec.py -q --no-plot &&
        mv rec.1 rec.norecord.1 && test ! -e rec.in && /usr/bin/python3 rec.py -q --no-plot --record &&
        /usr/bin/python3 fourbar.py -q --no-plot --record --out res --set "LB=0.36 m")
    same_in "Python: $n.in (Animate) is the C's" "c/$n.in" "py/$n.in"
    same_in "Python: rec.in with --record (none without) is the C's" ../rec.in py/rec.in
    same_in "Python: fourbar's res/correct/fourbar.in is the C's" c/res/correct/fourbar.in py/res/correct/fourbar.in
    same_in "Python: fourbar's res/perturbed/fourbar.in is the C's" c/res/perturbed/fourbar.in py/res/perturbed/fourbar.in
else echo "skip NAME.in of NAME.py: no /usr/bin/python3 with numpy and scipy"; fi
if [ $have_oct -eq 1 ]; then
    oct m "exit($n('quiet', true, 'plot', false))"
    oct m "exit(rec('quiet', true, 'plot', false))"; test ! -e m/rec.in || { echo "FAIL Octave: rec.in without 'record'"; fail=1; }
    oct m "exit(rec('quiet', true, 'plot', false, 'record', true))"
    oct m "exit(fourbar('quiet', true, 'plot', false, 'record', true, 'out', 'res', 'LB', 0.36))"
    same_in "Octave: $n.in (Animate) is the C's" "c/$n.in" "m/$n.in"
    same_in "Octave: rec.in with 'record', true is the C's" ../rec.in m/rec.in
    same_in "Octave: fourbar's res/correct/fourbar.in is the C's" c/res/correct/fourbar.in m/res/correct/fourbar.in
    same_in "Octave: fourbar's res/perturbed/fourbar.in is the C's" c/res/perturbed/fourbar.in m/res/perturbed/fourbar.in
else echo "skip NAME.in of NAME.m: no octave"; fi
exit $fail
