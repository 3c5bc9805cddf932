#!/bin/sh
# tier: slow
# tests/e2e/run_bad_input_py.sh - NAME.py's own bad input (language.md 10.5, 10.6, issue 26),
# the cases of tests/e2e/run_bad_input.sh for the C program: a --set of NaN, 0x10, 1e400,
# 1e-400, an empty value, a unit that does not match or that makes the value overflow, an --out
# that cannot be written (/proc, a directory in the way of NAME.2, a later run's directory that
# cannot be made) each give one line `NAME: error: ...`, the C program's, and exit 2, and
# nothing is written.  In the slow tier: it runs /usr/bin/python3 (skipped without NumPy and
# SciPy).
set -u
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/bad_input.sh"

# NAME.py takes the same options and gives the same messages (when NumPy and SciPy are there)
py=/usr/bin/python3
$py -c "import numpy, scipy" 2>/dev/null || { echo "python3-numpy and python3-scipy are not installed (make deps)"; exit 77; }
if true && (cd .. && "$mgc" -o osc.py osc.mg && "$mgc" -o two.py two.mg) >out.txt 2>err.txt; then
    # the program is ../NAME.py: run it through a wrapper named NAME in ..
    printf '#!/bin/sh\nexec %s "$(dirname "$0")/osc.py" "$@"\n' "$py" >../osc_py && chmod +x ../osc_py
    printf '#!/bin/sh\nexec %s "$(dirname "$0")/two.py" "$@"\n' "$py" >../two_py && chmod +x ../two_py
    bad "(NAME.py) --set k=nan" "^osc: error: --set k: 'nan' is not a number$" osc_py --set k=nan
    bad "(NAME.py) --set k=0x10" "^osc: error: --set k: '0x10' is not a number$" osc_py --set k=0x10
    bad "(NAME.py) --set k=1e400" "^osc: error: --set k: '1e400' is out of range$" osc_py --set k=1e400
    bad "(NAME.py) --set k=1e-400" "^osc: error: --set k: '1e-400' is out of range$" osc_py --set k=1e-400
    bad "(NAME.py) --set m=1e308 tonne" "^osc: error: --set m: '1e308 tonne' is out of range$" osc_py --set m=1e308 tonne
    bad "(NAME.py) --set k=" "^osc: error: --set k: no value; write --set k=VALUE \[unit\]$" osc_py --set k=
    bad "(NAME.py) --set k=2 s" "^osc: error: --set k: unit 's' does not match the dimension of 'k' \(kg/s\^2\)$" osc_py --set "k=2 s"
    bad "(NAME.py) --out /proc" "^osc: error: cannot create '/proc/osc\.1': " osc_py --out /proc
    mkdir -p res/osc.2; keep="res res/osc.2 "
    bad "(NAME.py) --out res with res/osc.2 a directory" "^osc: error: cannot create 'res/osc\.2': Is a directory$" osc_py --out res
    rm -rf res
    touch second; keep="second "
    bad "(NAME.py) two runs, 'second' a file" "^second/osc: error: cannot create directory 'second': Not a directory$" two_py
    rm -f second; keep=""
else
    echo "skip the NAME.py cases: no numpy and scipy for $py, or mgc -o osc.py failed"
fi
exit $fail
