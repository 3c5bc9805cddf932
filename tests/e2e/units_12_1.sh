#!/bin/sh
# Problem 12.1: the eight mass units of the problem, converted to kg by mgc
# (inputs/mass_units_12_1.mg), sort as mg < g < oz_m < lb_m < kg < slug < U.S. ton < metric ton,
# with the exact factors of language.md 9.3 (to the 7 digits the transcript prints).
set -u
out=$("$MGC" --echo "$MGC_TOP/inputs/mass_units_12_1.mg") || { echo "FAIL: mgc"; exit 1; }
printf '%s\n' "$out" | grep -- '->' | sed 's/.* = //' > values.txt
cat > want.txt <<'TXT'
1.000000E-06
0.001
0.02834952
0.4535924
1
14.5939
907.1847
1000
TXT
paste values.txt want.txt | awk '
    { v[NR] = $1 + 0; w = $2 + 0; d = v[NR] - w; if (d < 0) d = -d; if (d > 1e-6 * w) { print "FAIL: unit " NR " is " $1 ", expected " $2; bad = 1 } }
    END { for (i = 2; i <= NR; i++) if (!(v[i - 1] < v[i])) { print "FAIL: not increasing at " i; bad = 1 }
          if (NR != 8) { print "FAIL: " NR " values"; bad = 1 }
          if (!bad) print "mg < g < oz_m < lb_m < kg < slug < U.S. ton < metric ton: " v[1] " < " v[2] " < " v[3] " < " v[4] " < " v[5] " < " v[6] " < " v[7] " < " v[8] " kg"
          exit bad }'
