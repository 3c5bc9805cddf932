#!/bin/sh
# Script names that collide with mgc's own C names: a constant mg_a (mg_ is the prefix of
# mgc's locals) becomes s_mg_a in the C (it used to make mgc loop for ever), and a state y
# (the state vector's name) becomes y_; the program runs: x(1) = e^-2.
set -u
cat > names.mg <<'MG'
Constant mg_a = 2
Variable x', y'
x' = -mg_a*x
y' = x
Input x = 1, y = 0, tFinal = 1, tStep = 0.5
Output t, x, y
ODE() names
MG
timeout 20 "$MGC" names.mg || { echo "FAIL: mgc"; exit 1; }
grep -q 'const double s_mg_a = c\[0\];' names.c || { echo "FAIL: no s_mg_a in names.c"; exit 1; }
grep -q 'const double y_ = y\[1\];' names.c || { echo "FAIL: no y_ in names.c"; exit 1; }
./names -q --no-plot || { echo "FAIL: ./names"; exit 1; }
tail -1 names.1 | awk '{ e = $2 - exp(-2); e = e < 0 ? -e : e; printf "x(1) = %s, e^-2 = %.6e\n", $2, exp(-2); exit !(e < 1e-6) }'
