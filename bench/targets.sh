#!/bin/sh
# bench/targets.sh - the three targets on the orbit (inputs/orbit.mg) for 100 orbits: tFinal = 4099
# hours (one orbit is 40.99 hours, acceptance-orbit.md 1.5), 20496 rows, -q and no plots.  Prints
# wall and CPU seconds of ./orbit (C, CVODE Adams), python3 orbit.py (SciPy DOP853) and
# octave --eval orbit (ode45), each relative to the C program, and checks that the three last rows
# agree (the tables of tests/e2e/targets.sh).  Not a test: numbers only.
#   sh bench/targets.sh [MGC]
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
mgc=${1:-$top/mgc}
dir=$(mktemp -d "${TMPDIR:-/tmp}/mgc-targets.XXXXXX")
cd "$dir" || exit 1
cp "$top/inputs/orbit.mg" .
"$mgc" orbit.mg && "$mgc" -o orbit.m orbit.mg && "$mgc" -o orbit.py orbit.mg || exit 1
mkdir c py m && cp orbit.py py/ && cp orbit.m m/
tf=$((4099 * 3600))
timeit() {  # timeit LABEL DIR COMMAND...: "LABEL wall cpu"
    label=$1; d=$2; shift 2
    (cd "$d" && /usr/bin/time -f "%e %U %S" -o ../$label.time "$@" >/dev/null 2>../$label.err)
    awk -v l="$label" '{ printf "%s %.2f %.2f\n", l, $1, $2 + $3 }' $label.time
}
{
    timeit c c ../orbit -q --no-plot --set tFinal=$tf
    timeit py py /usr/bin/python3 orbit.py -q --no-plot --set tFinal=$tf
    timeit m m octave --no-gui --norc --eval "exit(orbit('tFinal', $tf, 'quiet', true, 'plot', false))"
    timeit octave_startup m octave --no-gui --norc --eval "exit(0)"
} >times.txt
awk 'NR == 1 { cw = $2; cc = $3 }
     { printf "%-15s wall %8.2f s (%6.1fx C)   cpu %8.2f s (%6.1fx C)\n", $1, $2, $2 / cw, $3, $3 / cc }' times.txt
echo "rows: C $(tail -n +6 c/orbit.2 | wc -l), Python $(tail -n +6 py/orbit.2 | wc -l), Octave $(tail -n +6 m/orbit.2 | wc -l)"
echo "last row of orbit.2:"
for t in c py m; do printf "  %-3s %s\n" $t "$(tail -1 $t/orbit.2)"; done
rm -rf "$dir"
