#!/bin/sh
# The 3-D chain of bench/gen_chain.sh (rigid bodies with full inertia matrices, joints about
# X and Y in turn, Kane, ODE(eqs, unknowns)) against the hand-written articulated-body
# algorithm of bench/aba_chain3d.c, which shares no code with mgc: the right-hand sides agree
# within 1e-10 (relative to max(1, |dy|)) at 1000 random states for n = 1, 2, 3, 5 and 8.
set -u
fail=0
cc=${CC:-cc}
for n in 1 2 3 5 8; do
    nm=chain3d_$n
    sh "$MGC_TOP/bench/gen_chain.sh" chain3d "$n" > "$nm.mg"
    "$MGC" --no-build "$nm.mg" || { echo "FAIL: mgc $nm.mg"; fail=1; continue; }
    printf '#define MODEL_C "%s/%s.c"\n#include "%s/bench/harness.c"\n' "$(pwd)" "$nm" "$MGC_TOP" > "h_$nm.c"
    $cc -O1 -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I"$MGC_TOP/runtime" -I"$MGC_TOP/bench" -DWITH_ABA3D \
        -o "h_$nm" "h_$nm.c" "$MGC_TOP/bench/aba_chain3d.c" "$MGC_TOP/build/libmgrt.a" \
        -lsundials_cvode -lsundials_nvecserial -lm || { echo "FAIL: harness for $nm"; fail=1; continue; }
    out=$(./"h_$nm" check 1000)
    echo "$nm: $out"
    case $out in *" ok") ;; *) echo "FAIL: $nm differs from the articulated body"; fail=1 ;; esac
done
exit $fail
