#!/bin/sh
# The pendulum on a cart with a mass and a length of its own for every link (bench/gen_chain.sh
# pendcartd: Kane's terms of the links below a joint are grouped with composite masses, the
# linear split builds each coefficient once), against the articulated-body algorithm of
# bench/aba_pendcart.c with the same per-link parameters: mgc's right-hand side equals the
# ABA's within 1e-10 (relative to max(1, |dy|)) at 1000 random states, for Kane and Lagrange
# at n = 3 and 7, and the program runs.  The ABA shares no code with mgc.
set -u
fail=0
cc=${CC:-cc}
for spec in "3 kane" "7 kane" "3 lagrange" "7 lagrange"; do
    set -- $spec
    nm=pd_$2_$1
    sh "$MGC_TOP/bench/gen_chain.sh" pendcartd "$1" "$2" ode "$nm" > "$nm.mg"
    grep -q '^Constant  m2 = ' "$nm.mg" || { echo "FAIL: $nm.mg has no per-link masses"; fail=1; continue; }
    "$MGC" --no-build "$nm.mg" || { echo "FAIL: mgc $nm.mg"; fail=1; continue; }
    printf '#define MODEL_C "%s/%s.c"\n#include "%s/bench/harness.c"\n' "$(pwd)" "$nm" "$MGC_TOP" > "h_$nm.c"
    $cc -O2 -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I"$MGC_TOP/runtime" -I"$MGC_TOP/bench" -DWITH_ABA \
        -o "h_$nm" "h_$nm.c" "$MGC_TOP/bench/aba_pendcart.c" "$MGC_TOP/build/libmgrt.a" \
        -lsundials_cvode -lsundials_nvecserial -lm || { echo "FAIL: harness for $nm"; fail=1; continue; }
    out=$(./"h_$nm" check 1000)
    echo "$nm: $out"
    case $out in *" ok") ;; *) echo "FAIL: $nm differs from the articulated body"; fail=1 ;; esac
    mkdir -p "run_$nm"
    (cd "run_$nm" && ../"h_$nm" run-mgc -q --no-plot --set tFinal=1) && [ -s "run_$nm/$nm.1" ] \
        || { echo "FAIL: $nm does not run"; fail=1; }
done
exit $fail
