#!/bin/sh
# tests/e2e/mutants.sh - the deterministic mutation test (issue 16): a fixed, seeded set of
# mutants of every seed script of the fuzz corpus (tests/fuzz/corpus.sh: inputs/, tests/errors/,
# the fuzz seeds and regressions, the scripts of tests/, the here-documents of tests/e2e/ and the
# code examples of language.md), made by tests/fuzz/mutate.awk (characters deleted and inserted,
# tokens of the language inserted and dropped, lines duplicated, deleted, moved, swapped, names
# replaced, the file truncated), each run through `mgc --no-build` under a limit of CPU time (ten times it on the clock).
# It fails on any signal (a crash), a hang (over LIMIT s), an exit status other than 0, 1 or 2,
# an exit 1 without a `FILE:LINE:COL: error:` diagnostic, or an exit 2 without an error line.
#   MUTANTS=N   mutants in all, spread evenly over the seeds (default 2 per seed, about 400,
#               45 s on 2 busy cores; make mutants N=... for a longer run)
#   MUTANT_SEED=S  another fixed set (default 16)
#   MUTANTS_KEEP=DIR  where failing mutants are copied (default ./mutants-failed)
#   MUTANTS_JOBS=J    mgc processes at a time (default 2)
#   MUTANTS_CC=1      also compile and link the C of every mutant mgc accepts ($CC -O0 -Wall
#               -Wextra -Werror with libmgrt and CVODE): C that does not compile fails the
#               mutant (issue 26; tests/e2e/mutants_cc.sh)
#   MUTANTS_OF=accepted  mutate only the seeds that mgc accepts (exit 0), so that many mutants
#               are accepted too
# Ends with `mutants: N mutants of S seeds: A compiled, B rejected with diagnostics, C exit 2, 0 failed ...`.
set -u
. "$(dirname "$0")/lib/common.sh"
limit=${MUTANT_LIMIT:-10}
[ -n "${ASAN_OPTIONS:-}" ] && limit=60

if [ "${1:-}" = "--batch" ]; then
    # --batch RESULTS FILE...: run each mutant in a work directory of its own, one line per mutant
    # to RESULTS: `ok0 FILE`, `ok1 FILE`, `ok2 FILE` or `FAIL FILE reason`
    shift; res=$1; shift
    work=$(mktemp -d "${TMPDIR:-/tmp}/mgc-mutant.XXXXXX")
    for f in "$@"; do
        # empty the work directory if the last mutant left files (no process otherwise)
        for x in "$work"/*; do [ -e "$x" ] && rm -rf "$work"/* 2>/dev/null; break; done
        # the limit is CPU time (a loaded machine does not fail a mutant), ten times that on the clock
        (cd "$work" && ulimit -t "$limit" && exec timeout -s KILL $((limit * 10)) "$mgc" --no-build "$f") >"$work.out" 2>"$work.err"
        rc=$?
        b=${f##*/}
        case $rc in
        0) why=""
           if [ "${MUTANTS_CC:-0}" = 1 ]; then
               for c in $(cd "$work" && find . -name '*.c' | sort); do
                   (cd "$work" && exec timeout -s KILL 120 ${CC:-cc} -O0 -std=c11 -D_DEFAULT_SOURCE -Wall -Wextra -Werror \
                       -I"$top/runtime" -o "${c%.c}.prog" "$c" "$top/build/libmgrt.a" -lsundials_cvode \
                       -lsundials_nvecserial -lm) >"$work.cc" 2>&1 ||
                       why="its C ($c) does not compile: $(grep -m1 -E 'error|warning' "$work.cc")"
               done
           fi
           if [ -n "$why" ]; then echo "FAIL $f $why"; else echo "ok0 $f"; fi ;;
        1) if grep -Eq "^[^:]*$b:[0-9]+:[0-9]+: error: " "$work.err"; then echo "ok1 $f"
           else echo "FAIL $f exit 1 without a FILE:LINE:COL diagnostic: $(head -1 "$work.err")"; fi ;;
        2) if grep -q "error: " "$work.err"; then echo "ok2 $f"; else echo "FAIL $f exit 2 without an error line"; fi ;;
        137) echo "FAIL $f hang: killed after $((limit * 10)) s on the clock" ;;
        152) echo "FAIL $f hang: more than $limit s of CPU time" ;;
        *) if [ $rc -gt 128 ]; then echo "FAIL $f signal $((rc - 128)) (exit $rc)"
           else echo "FAIL $f exit status $rc: $(head -1 "$work.err")"; fi ;;
        esac
    done >>"$res"
    rm -rf "$work" "$work.out" "$work.err" "$work.cc"
    exit 0
fi

seed=${MUTANT_SEED:-16}
keep=${MUTANTS_KEEP:-$(pwd)/mutants-failed}
# not NAME.d: the Makefile includes build/*/*.d, and make mutants runs in build/mutants
dir=$(pwd)/mutants.dir
rm -rf "$dir" && mkdir -p "$dir/corpus" "$dir/m" || exit 1
sh "$top/tests/fuzz/corpus.sh" "$dir/corpus" >"$dir/corpus.log" || { cat "$dir/corpus.log"; exit 1; }
if [ "${MUTANTS_OF:-all}" = accepted ]; then
    # only the seeds mgc accepts (exit 0 with --no-build), each tried in a directory of its own
    for s in "$dir"/corpus/*.mg; do
        rm -rf "$dir/try" && mkdir "$dir/try"
        (cd "$dir/try" && exec timeout -s KILL "$limit" "$mgc" --no-build "$s") >/dev/null 2>&1 || rm -f "$s"
    done
    rm -rf "$dir/try"
fi
nseeds=$(ls "$dir/corpus" | wc -l)
[ "$nseeds" -gt 0 ] || { echo "no seeds"; exit 1; }
total=${MUTANTS:-$((2 * nseeds))}
per=$(( (total + nseeds - 1) / nseeds ))
j=0
for s in "$dir"/corpus/*.mg; do
    j=$((j + 1))
    b=${s##*/}
    awk -v seed=$((seed * 7919 + j)) -v n=$per -v out="$dir/m/${b%.mg}" -f "$top/tests/fuzz/mutate.awk" "$s"
done
nm=$(ls "$dir/m" | wc -l)
start=$(date +%s)
: >"$dir/results"
# two at a time; batches of 25 mutants
ls "$dir/m" | sed "s|^|$dir/m/|" | xargs -P "${MUTANTS_JOBS:-2}" -n 25 sh "$0" --batch "$dir/results"
took=$(( $(date +%s) - start ))
c0=$(grep -c '^ok0' "$dir/results"); c1=$(grep -c '^ok1' "$dir/results"); c2=$(grep -c '^ok2' "$dir/results")
nf=$(grep -c '^FAIL' "$dir/results")
ncrash=$(grep -c '^FAIL .* signal ' "$dir/results"); nhang=$(grep -c '^FAIL .* hang: ' "$dir/results")
done_n=$(wc -l <"$dir/results")
if [ "$nf" -gt 0 ] || [ "$done_n" -ne "$nm" ]; then
    mkdir -p "$keep"
    grep '^FAIL' "$dir/results" | head -20
    grep '^FAIL' "$dir/results" | while read -r _ f _; do cp "$f" "$keep/"; done
    echo "mutants: $nm mutants of $nseeds seeds: $nf FAILED ($ncrash crashes, $nhang hangs; $done_n results) in $took s; failing mutants in $keep"
    exit 1
fi
rm -rf "$dir"
cc=""; [ "${MUTANTS_CC:-0}" = 1 ] && cc=" (their C compiled and linked)"
echo "mutants: $nm mutants of $nseeds seeds (seed $seed): $c0 compiled$cc, $c1 rejected with diagnostics, $c2 exit 2, 0 failed (0 crashes, 0 hangs), in $took s"
