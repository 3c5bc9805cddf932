#!/bin/sh
# tests/e2e/run_bad_input.sh - a generated program's own bad input (language.md 10.5, issue 26):
# a --set of NaN, Inf, 1e400, an empty value, a unit that does not match, a value that a unit
# makes overflow, a number written as C but not as the language writes it (0x10, nan), and an
# --out that cannot be written (a read-only file system, a file in the way of the directory, a
# directory in the way of a table or of the plot script, a later run's directory) each give one
# line `NAME: error: ...` on standard error and exit 2, and nothing is written: no table, plot
# script, CSV file or directory, also when some of them could have been created; and the same
# for NAME.py, which takes the same options (tests/e2e/run_bad_input_py.sh, in the slow tier).
set -u
. "$(dirname "$0")/lib/common.sh"
. "$(dirname "$0")/lib/bad_input.sh"

bad "--set k=nan" "^osc: error: --set k: 'nan' is not a number$" osc --set k=nan
bad "--set k=NaN" "^osc: error: --set k: 'NaN' is not a number$" osc --set k=NaN
bad "--set k=inf" "^osc: error: --set k: 'inf' is not a number$" osc --set k=inf
bad "--set k=-Infinity" "^osc: error: --set k: '-Infinity' is not a number$" osc --set k=-Infinity
bad "--set k=0x10" "^osc: error: --set k: '0x10' is not a number$" osc --set k=0x10
bad "--set k=1e400" "^osc: error: --set k: '1e400' is out of range$" osc --set k=1e400
bad "--set x=-1E400 m" "^osc: error: --set x: '-1E400' is out of range$" osc --set "x=-1E400 m"
bad "--set k=1e-400" "^osc: error: --set k: '1e-400' is out of range$" osc --set k=1e-400
bad "--set m=1e308 tonne (overflows in SI)" "^osc: error: --set m: '1e308 tonne' is out of range$" osc --set m=1e308 tonne
bad "--set k= (no value)" "^osc: error: --set k: no value; write --set k=VALUE \[unit\]$" osc --set k=
bad "--set 'k= N/m' (a unit, no value)" "^osc: error: --set k: 'N/m' is not a number$" osc --set "k= N/m"
bad "--set k=2 s (a unit that does not match)" "^osc: error: --set k: unit 's' does not match the dimension of 'k' \(kg/s\^2\)$" osc --set "k=2 s"
bad "--set tFinal=1 kg" "^osc: error: --set tFinal: unit 'kg' does not match the dimension of 'tFinal' \(s\)$" osc --set tFinal=1 kg
bad "--set x'=2 m (a unit of x, not x')" "^osc: error: --set x': unit 'm' does not match the dimension of 'x'' \(m/s\)$" osc --set "x'=2 m"

# --out that cannot be written (tests run as root: chmod does not stop writes, /sys and /proc do)
bad "--out /sys/osc-out (read-only)" "^osc: error: cannot create directory '/sys/osc-out': " osc --out /sys/osc-out
bad "--out /proc" "^osc: error: cannot create '/proc/osc\.1': " osc --out /proc
touch afile; keep="afile "
bad "--out afile (a file)" "^osc: error: cannot create directory 'afile': Not a directory$" osc --out afile
bad "--out afile/sub" "^osc: error: cannot create directory 'afile/sub': Not a directory$" osc --out afile/sub
rm -f afile
# a directory in the way of the second table: the first is not written either
mkdir -p res/osc.2; keep="res res/osc.2 "
bad "--out res with res/osc.2 a directory" "^osc: error: cannot create 'res/osc\.2': Is a directory$" osc --out res
rm -rf res
# in the way of the plot script of list 2, in the current directory
mkdir -p osc.2.plt; keep="osc.2.plt "
bad "osc.2.plt a directory" "^osc: error: cannot create 'osc\.2\.plt': Is a directory$" osc
rm -rf osc.2.plt
# two runs: the second run's directory cannot be made; the first run writes nothing either
touch second; keep="second "
bad "two runs, 'second' a file" "^second/osc: error: cannot create directory 'second': Not a directory$" two
rm -f second
mkdir -p o && touch o/second; keep="o o/second "
bad "two runs, --out o, o/second a file" "^second/osc: error: cannot create directory 'o/second': Not a directory$" two --out o
rm -rf o; keep=""

# and the same program with good input writes its files
../osc -q --no-plot --set k=8 --set "m=2 kg" --out good >out.txt 2>err.txt
check "osc with good input: exit 0" test $? -eq 0
check "osc with good input: good/osc.1, good/osc.2, good/osc.2.plt" test -s good/osc.1 -a -s good/osc.2 -a -s good/osc.2.plt
rm -rf good

exit $fail
