#!/bin/sh
# ODE(eqs, unknowns) with coefficient matrices of every kind the C solves: each system is
# A(t) (x'' + x) = 0, so whatever A is, x'' = -x and x_i = x_i(0) cos(t).  Checked against
# cos(t) within 1e-6 at every print time:
#   spd     symmetric positive definite 3x3 that changes with t: the unrolled L D L^T in the C
#   arrow   symmetric with zeros whose fill-in the unrolled factorization must keep
#   diag    symmetric with no coupling at all (every off-diagonal entry skipped)
#   indef   symmetric indefinite (pivot d_1 = -3): the unrolled code hands it over to
#           mgrt_linear_solve at every call (Cholesky fails, LU with pivoting)
#   swap    symmetric with a zero first pivot: the same (the unrolled code alone would
#           divide by zero)
#   general not symmetric: mgrt_linear_solve only, no unrolled code in the C
set -u
fail=0
write() {   # name a11 a12 a13 a21 a22 a23 a31 a32 a33
    n=$1; shift
    cat > "$n.mg" <<MG
Variable x1'', x2'', x3''
Input x1 = 1, x2 = 0.5, x3 = -0.25, x1' = 0, x2' = 0, x3' = 0, tFinal = 6, tStep = 0.1
Output t, x1, x2, x3
Eq[1] = ($1)*(x1'' + x1) + ($2)*(x2'' + x2) + ($3)*(x3'' + x3)
Eq[2] = ($4)*(x1'' + x1) + ($5)*(x2'' + x2) + ($6)*(x3'' + x3)
Eq[3] = ($7)*(x1'' + x1) + ($8)*(x2'' + x2) + ($9)*(x3'' + x3)
ODE( Eq, x1'', x2'', x3'' ) $n
MG
}
write spd     '2+sin(t)' 1 0.5   1 3 'cos(t)'   0.5 'cos(t)' 2
write arrow   4 1 1   1 3 0   1 0 2
write diag    2 0 0   0 3 0   0 0 '4+sin(t)'
write indef   1 2 0   2 1 0   0 0 1
write swap    0 1 0   1 0 0   0 0 1
write general 2 1 0   0.5 3 0   0 0 1
for n in spd arrow diag indef swap general; do
    "$MGC" --units=off "$n.mg" || { echo "FAIL: mgc $n.mg"; fail=1; continue; }
    ${CC:-cc} -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I"$MGC_TOP/runtime" -c -o "$n.o" "$n.c" \
        || { echo "FAIL: $n.c has warnings"; fail=1; }
    ./"$n" -q --no-plot || { echo "FAIL: ./$n"; fail=1; continue; }
    unrolled=no
    grep -q 'A = L D L^T' "$n.c" && unrolled=yes
    case $n in general) want=no ;; *) want=yes ;; esac
    [ $unrolled = $want ] || { echo "FAIL: $n: unrolled L D L^T in the C: $unrolled (expected $want)"; fail=1; }
    tail -n +6 "$n.1" | awk -v n="$n" -v u="$unrolled" '
        { c = cos($1); e1 = $2 - c; e2 = $3 - 0.5 * c; e3 = $4 + 0.25 * c
          for (i = 1; i <= 3; i++) { e = i == 1 ? e1 : i == 2 ? e2 : e3; if (e < 0) e = -e; if (e > m) m = e }
          rows++ }
        END { printf "%-8s unrolled %-3s %d rows, largest error against cos(t) %.2e (limit 1e-6)\n", n, u, rows, m
              exit !(rows == 61 && m < 1e-6) }' || fail=1
done
# the arrow matrix: its (3,2) entry is zero but the factor's l_2_1 is not (fill-in)
grep -q 'mg_w2_1 = -mg_w2_0\*mg_l1_0;' arrow.c || { echo "FAIL: arrow.c lost the fill-in l_2_1"; fail=1; }
grep -q 'mg_w1_0\|mg_w2_0\|mg_w2_1' diag.c && { echo "FAIL: diag.c factors zeros"; fail=1; }

# a row with a zero right-hand side and nothing below it: its 1/d is never needed (and not
# declared: the C must compile without warnings); x = 0.1 cos(sqrt(5) t), y = t
cat > zerob.mg <<'MG'
Constant m1 = 2 kg, m2 = 3 kg, k = 10 N/m
Variable x'', y''
Zero[1] = m1*x'' + k*x
Zero[2] = m2*y''
Input x = 0.1 m, x' = 0 m/s, y = 0 m, y' = 1 m/s
Input tFinal = 1 s, tStep = 0.1 s
Output t s, x m, y m
ODE( Zero, x'', y'' ) zerob
MG
"$MGC" zerob.mg && ${CC:-cc} -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I"$MGC_TOP/runtime" -c -o zerob.o zerob.c \
    && ./zerob -q --no-plot || { echo "FAIL: zerob"; fail=1; }
tail -n +6 zerob.1 | awk '{ e = $2 - 0.1 * cos(sqrt(5) * $1); f = $3 - $1; e = e < 0 ? -e : e; f = f < 0 ? -f : f
                            if (e > m) m = e; if (f > m) m = f }
    END { printf "zerob    largest error %.2e (limit 1e-6)\n", m; exit !(m < 1e-6) }' || fail=1

# entries that agree for positive values only are not symmetric: abs(q) and q with q < 0
# (x'' = 8/17, y'' = 2/17; taken as symmetric it would give 8/15 and 2/15)
cat > abssym.mg <<'MG'
Constant q = -0.5 noUnits
Variable x'', y''
Zero[1] = 2*x'' + abs(q)*y'' - 1
Zero[2] = q*x'' + 2*y''
Input x = 0, x' = 0, y = 0, y' = 0
Input tFinal = 1, tStep = 0.5
Output t, x'', y''
ODE( Zero, x'', y'' ) abssym
MG
"$MGC" abssym.mg && ./abssym -q --no-plot || { echo "FAIL: abssym"; fail=1; }
tail -1 abssym.1 | awk '{ e = $2 - 8 / 17; f = $3 - 2 / 17; e = e < 0 ? -e : e; f = f < 0 ? -f : f
    printf "abssym   x\047\047 = %s, y\047\047 = %s (8/17, 2/17)\n", $2, $3; exit !(e < 1e-6 && f < 1e-6) }' || fail=1
exit $fail
