#!/bin/sh
# A large coefficient matrix is assembled by several C functions (mgc --split, default 3000
# nodes): the pendulum on a cart with 30 links (bench/gen_chain.sh), with a spring on the
# cart through an assigned name (Fc) so that model_solve computes a name and hands it to
# the parts.  Its model_solve comes in two parts or more that compile warning-free, and the
# program writes the same table as the one-function C of --split=0 (within 1e-12 of each
# column's largest value; the arithmetic is the same, only its place differs).
set -u
fail=0
sh "$MGC_TOP/bench/gen_chain.sh" pendcart 30 kane ode big \
    | sed 's|^Kane = |Constant kc = 2 N/m\nFc = -kc*x\nC.AddForce( Fc*Nx> )\nKane = |' > big.mg
grep -q '^Fc = -kc\*x$' big.mg || { echo "FAIL: could not add the spring"; exit 1; }
mkdir -p split one
(cd split && "$MGC" --eom=dense ../big.mg) || { echo "FAIL: mgc (split)"; exit 1; }
(cd one && "$MGC" --eom=dense --split=0 ../big.mg) || { echo "FAIL: mgc --split=0"; exit 1; }
parts=$(grep -c '^static void model_solve_part[0-9]*(' split/big.c)
echo "split/big.c: $parts parts, $(wc -c < split/big.c) bytes; one/big.c: $(grep -c '^static void model_solve_part' one/big.c) parts"
[ "$parts" -ge 2 ] || { echo "FAIL: expected model_solve in parts"; fail=1; }
grep -q 'mg_n\[0\] = Fc;' split/big.c || { echo "FAIL: the name Fc is not passed to the parts"; fail=1; }
grep -q 'const double Fc = mg_n\[0\];' split/big.c || { echo "FAIL: no part reads Fc"; fail=1; }
${CC:-cc} -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I"$MGC_TOP/runtime" -c -o split/big.o split/big.c \
    || { echo "FAIL: split/big.c has warnings"; fail=1; }
(cd split && ./big -q --no-plot --set tFinal=2) || { echo "FAIL: ./big (split)"; fail=1; }
(cd one && ./big -q --no-plot --set tFinal=2) || { echo "FAIL: ./big (one function)"; fail=1; }
paste split/big.1 one/big.1 | tail -n +6 | awk '
    { n = NF / 2; for (i = 1; i <= n; i++) { d = $i - $(i + n); if (d < 0) d = -d; if (d > e[i]) e[i] = d
                                             a = $i < 0 ? -$i : $i; if (a > s[i]) s[i] = a } rows++ }
    END { for (i = 1; i <= n; i++) { r = e[i] / (s[i] > 0 ? s[i] : 1); if (r > w) w = r }
          printf "%d rows, largest difference %.2e of a column maximum (limit 1e-12)\n", rows, w
          exit !(rows == 201 && w <= 1e-12) }' || fail=1
exit $fail
