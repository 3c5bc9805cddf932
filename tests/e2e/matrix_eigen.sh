#!/bin/sh
# tests/e2e/matrix_eigen.sh - GetEigen (language.md 0.9) against closed forms:
#  * two masses between three springs (tests/scripts/two_mass_chain.mg, Kane's equations, M and K by
#    D): the eigenvalues of GetInverse(M)*K are omega^2 = (s11 + s22)/2 -+ sqrt(((s11 - s22)/2)^2 + s12)
#    to 1e-12 relative, those of the state matrix [0, I; -M^-1*K, -M^-1*C] (a block literal) are
#    +-i*omega to 1e-12 (real parts below 1e-12*|lambda|), in the order of 0.9 (-omega2, -omega1,
#    omega1, omega2), and the eigenvectors V satisfy K*V = M*V*diag(omega^2) to 1e-12 of K;
#  * inertia dyadics (tests/scripts/principal_axes.mg): a body with a product of inertia has the
#    principal moments 2, 4, 5 and the axes (Bx> -+ By>)/sqrt(2), Bz>, orthonormal to 1e-14; a
#    dyadic with moments 1, 2, 4 along the axes of a frame turned by three angles has those moments
#    to 1e-14 and those axes (up to sign) to 1e-14;
#  * the numbers are the values at compile time (7.7): an Input value of a constant counts.
set -u
. "$(dirname "$0")/lib/common.sh"
for s in tests/scripts/two_mass_chain.mg tests/scripts/principal_axes.mg; do
    "$mgc" --echo --no-build "$top/$s" >echo.txt 2>err.txt || { echo "FAIL: mgc $s"; cat err.txt; exit 1; }
    [ -s err.txt ] && { echo "FAIL: diagnostics of $s"; cat err.txt; exit 1; }
    sed -n 's/^-> ([0-9]*) //p' echo.txt >>got.txt
done
for want in 'M = [m1, 0;  0, m2]' 'K = [k1 + k2, -k2;  -k2, k2 + k3]' 'W2 = [58.33333;  100]' \
    'Lo = 58.33333' 'Hi = 100' 'Moments = [2;  4;  5]' 'Pm = [1;  2;  4]' \
    'Axes = [0.7071068, 0.7071068, 0;  -0.7071068, 0.7071068, 0;  0, 0, 1]' \
    'Sm = [0, 0, 1, 0;  0, 0, 0, 1;  -(k1+k2)/m1, k2/m1, 0, 0;  k2/m2, -(k2+k3)/m2, 0, 0]'; do
    check "response $want" grep -qxF -- "$want" got.txt
done
# small NAME TOL [COUNT]: every number of NAME's response is at most TOL in magnitude (COUNT of them)
small() {
    awk -v m="$1" -v tol="$2" -v cnt="${3:-0}" '
        $1 == m && $2 == "=" { line = $0; sub(/^[^=]*= \[?/, "", line); sub(/\]$/, "", line)
            n = split(line, x, /[,;] +/); bad = 0
            for (i = 1; i <= n; i++) { v = x[i] + 0; if (x[i] !~ /^-?[0-9.]+(E[-+][0-9]+)?$/) bad++; if (v < 0) v = -v; if (v > tol) bad++ }
            found = 1; ok = bad == 0 && (cnt == 0 || n == cnt); exit }
        END { exit (found && ok) ? 0 : 1 }' got.txt
}
check "omega1^2 to 1e-12 relative" small Err1 1e-12 1
check "omega2^2 to 1e-12 relative" small Err2 1e-12 1
check "+i*omega1 to 1e-12" small ErrW1 1e-12 1
check "+i*omega2 to 1e-12" small ErrW2 1e-12 1
check "-i*omega1 to 1e-12" small ErrW1n 1e-12 1
check "-i*omega2 to 1e-12" small ErrW2n 1e-12 1
check "real parts of +-i*omega below 1e-11" small Re 1e-11 4
check "K*V = M*V*diag(omega^2) to 1e-12 of K (250 N/m)" small Res 2.5e-10 4
check "principal moments 2, 4, 5 to 1e-14" small ErrMoments 1e-14 3
check "principal axes orthonormal to 1e-14" small Orth 1e-14 9
check "moments 1, 2, 4 of the turned dyadic to 1e-14" small ErrPm 1e-14 3
check "its axes orthonormal to 1e-14" small OrthU 1e-14 9
check "its axes those of the turned frame, up to sign: U^T*B_C diagonal" \
    awk '$1 == "G" && $2 == "=" { line = $0; sub(/^[^=]*= \[/, "", line); sub(/\]$/, "", line)
        n = split(line, x, /[,;] +/); bad = n != 9
        for (i = 1; i <= n; i++) if ((i - 1) % 4 != 0) { v = x[i] + 0; if (v < 0) v = -v; if (v > 1e-14) bad = 1 }
        found = 1; exit }
        END { exit (found && !bad) ? 0 : 1 }' got.txt
check "and each diagonal element +-1 to 1e-14" small ErrG 1e-14 9
# the numbers are the values at compile time (7.7): a constant given its value by Input has it
cat >ct.mg <<'MG'
Constant k, m = 2 kg
Input k = 100 N/m
W = GetEigen( [k/m, 0; 0, 2*k/m] )
Wi = GetInverse( [k, 0, 0, 0; 0, k, 0, 0; 0, 0, m, 0; 0, 0, 0, m] )
MG
"$mgc" --echo --no-build ct.mg >ct.txt 2>ct.err
check "GetEigen and GetInverse with a value given by Input" sh -c '[ ! -s ct.err ] &&
    grep -qxF -- "-> (4) W = [50;  100]" ct.txt && grep -qxF -- "-> (6) Wi = [0.01, 0, 0, 0;  0, 0.01, 0, 0;  0, 0, 0.5, 0;  0, 0, 0, 0.5]" ct.txt'
exit $fail
