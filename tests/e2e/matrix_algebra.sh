#!/bin/sh
# tests/e2e/matrix_algebra.sh - the matrix algebra of language.md 0.9 (tests/scripts/matrix_algebra.mg),
# each response against its value worked by hand: sums, products (a row times a column is a scalar),
# M/k, M^2, an array as a column, the symbolic determinant, trace and inverse, exact 3x3 and 4x4
# determinants and inverses, ranges in indices, block literals, GetElement's four forms, GetRows and
# GetColumns (counts and selections), the identity, zero and diagonal matrices, matrices of vectors
# (Dot and Cross with a vector, a product with a matrix of scalars); and the numeric
# inverse of a 5x5: GetInverse(F)*F and F*GetInverse(F) are the identity to 1e-14 in every element;
# and a matrix entry that is 0 fits every dimension (9.6), also as a factor of a product.
set -u
. "$(dirname "$0")/lib/common.sh"
"$mgc" --echo --no-build "$top/tests/scripts/matrix_algebra.mg" >echo.txt 2>err.txt || { echo "FAIL: mgc"; cat err.txt; exit 1; }
[ -s err.txt ] && { echo "FAIL: diagnostics"; cat err.txt; exit 1; }
cat >want.txt <<'TXT'
A = [1, 2;  3, 4]
Sum = [1, 3;  4, 4]
Dif = [1, 0;  1, 4]
Prod = [2, 1;  4, 3]
Half = [1/2, 1;  3/2, 2]
Sq = [7, 10;  15, 22]
Fib = [21, 13;  13, 8]
Inner = 32
Outer = [4, 8, 12;  5, 10, 15;  6, 12, 18]
ArrSum = [11;  13;  15]
ArrRow = [7, 14, 21;  8, 16, 24;  9, 18, 27]
Part = [8;  9]
SSt = [p^2 + q^2, 0;  0, p^2 + q^2]
detS = p^2 + q^2
trS = 2*p
invS = [p/(p^2+q^2), -q/(p^2+q^2);  q/(p^2+q^2), p/(p^2+q^2)]
detT3 = 6
invT3 = [2/3, 1/6, -1/2;  0, 1/2, -1/2;  -1/3, -1/3, 1]
I3 = [1, 0, 0;  0, 1, 0;  0, 0, 1]
detT4 = 5
detH4 = 1/6048000
det13 = 1594323
Blk = [0, 0, 1, 0;  0, 0, 0, 1;  -1, -2, 0, -1;  -3, -4, -1, 0]
Low = [-1, -2;  -3, -4]
Row2 = [0, 0, 0, 1]
Col3 = [1;  0;  0;  -1]
Mid = [0, 0;  -2, 0]
Stack = [4;  5;  6;  7;  8;  9]
Side = [4, 7, 8;  5, 8, 10;  6, 9, 12]
Border = [1, 2, 4;  3, 4, 5;  1, 2, 7]
e1 = -2
e2 = 8
e3 = [1, 0;  0, 1]
e4 = [8;  9]
nr = 3
nc = 3
Rsel = [-3, -4, -1, 0;  0, 0, 1, 0;  0, 0, 0, 1]
Csel = [1, 0, 0;  0, 1, 0;  0, -1, -1;  -1, 0, -3]
Id23 = [1, 0, 0;  0, 1, 0]
Id3 = [1, 0, 0;  0, 1, 0;  0, 0, 1]
Z32 = [0, 0;  0, 0;  0, 0]
Z2 = [0, 0;  0, 0]
Dg = [7, 0, 0;  0, 8, 0;  0, 0, 9]
DgRow = [1, 0, 0;  0, 2, 0;  0, 0, 3]
DgOf = [2;  3;  2]
Dx = [p, 0, 0;  0, p, 0;  0, 0, p]
Dxy = [q, 0, 0;  0, q, 0]
DotV = [1, 0;  0, 1]
CrossV = [-Ny>, p*Nx>;  0>, Nx> - Ny>]
ProdV = [Nx> + 2*Nz>, 2*Nx> + (p+2)*Ny>;  3*Nx> + 4*Nz>, 4*Nx> + (3*p+4)*Ny>]
TXT
sed -n 's/^-> ([0-9]*) //p' echo.txt >got.txt
while IFS= read -r want; do
    grep -qxF -- "$want" got.txt || { echo "FAIL: no response '$want'"; fail=1; }
done <want.txt
[ $fail -eq 0 ] && echo "ok   $(wc -l <want.txt) responses equal to their values by hand"
# the numeric inverse of the 5x5: every element of F^-1*F - I and F*F^-1 - I within 1e-14
for m in R5 L5; do
    check "$m: 25 elements within 1e-14 of the identity's" awk -v m="$m" '
        $1 == m && $2 == "=" { line = $0; sub(/^[^=]*= \[/, "", line); sub(/\]$/, "", line)
            n = split(line, x, /[,;] +/); bad = 0
            for (i = 1; i <= n; i++) { v = x[i] + 0; if (v < 0) v = -v; if (v > 1e-14) bad++ }
            found = 1; exit (n == 25 && bad == 0) ? 0 : 1 }
        END { if (!found) exit 1 }' got.txt
done
# a matrix entry that simplifies to 0 fits every dimension (9.6), also as a factor of a product:
# max(abs(K11/m), abs(K12/m)) with K12 = 0 is no mismatch; a real one is still reported
cat >zero.mg <<'MG'
Constant m = 2 kg, k = 3 N/m
Variable x1'', x2''
Kmat = D([k*x1; m*x1''], [x1, x2])
K11 = Kmat[1, 1]
K12 = Kmat[1, 2]
z = max(abs(K11/m), abs(K12/m), abs(2*K12^2/m))
Kd = Kmat/m
w = max(abs(Kd[1, 1]), abs(Kd[1, 2]))
bad = max(abs(K11/m), abs(K11))
MG
"$mgc" --no-build zero.mg >out.txt 2>&1
check "0 entries fit every dimension; one mismatch reported" sh -c '
    [ $(grep -c ": error:" out.txt) -eq 1 ] &&
    grep -qF "zero.mg:9:23: error: the arguments of max must have one dimension: '"'"'abs(K11/m)'"'"' is 1/s^2, '"'"'abs(K11)'"'"' is kg/s^2" out.txt'
exit $fail
