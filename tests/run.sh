#!/bin/sh
# tests/run.sh [--quick | --slow | --all] [-j N] [NAME...] - runs the unit test binaries
# (build/tests/test_*, built from tests/unit/test_*.c by `make unit-tests`) and the end-to-end
# scripts (tests/e2e/*.sh), each in a fresh scratch directory, with MGC_TOP (the checkout) and
# MGC (its ./mgc) in the environment.  A test passes with exit 0, is skipped with exit 77 (its
# last line of output says why), fails otherwise (the end of its log is shown and the scratch
# directory kept).
#
# Tiers (tests/README.md): a test is in the quick tier unless one of the first 10 lines of its
# source is the marker `# tier: slow` (an e2e script) or `/* tier: slow */` (a unit test's .c).
#   --quick   the quick tier only: `make test`, at most 90 s on the project's 2-core machine
#   --slow    the slow tier only
#   --all     both tiers: `make check` (the default)
# NAME... runs only the tests whose file name contains one of the NAMEs (within the tier).
# -j N runs N tests at a time (default: MGC_TEST_JOBS, else the number of processors); lines
# are then printed as tests finish.
#
# Each test's line gives its tier, its wall-clock time and the CPU time (user + system) of its
# processes, in seconds.  Then the totals, the five slowest tests, the logs of failed tests,
# and last the summary line "N passed, M failed" (", K skipped" when some were skipped).
top=$(cd "$(dirname "$0")/.." && pwd)
export MGC_TOP="$top" MGC="$top/mgc"
# language.md 0.12: tests that run several mgc at once set its memory budget (4 GB each unless
# the environment says otherwise; tests/e2e/memory_budget.sh sets a small one)
export MGC_MEMORY_LIMIT="${MGC_MEMORY_LIMIT:-4000}"

# cpu_of_times FILE: the CPU seconds (user + system) of a shell's finished children, from the
# output of `times` saved in FILE (`times` must run in that shell, not in a $(...) subshell)
cpu_of_times() {
    awk 'NR == 2 { t = 0
        for (i = 1; i <= 2; i++) { split($i, p, "m"); sub("s", "", p[2]); t += p[1] * 60 + p[2] }
        printf "%.2f", t }' "$1"
}
now() { date +%s.%N; }

if [ "${1:-}" = "--one" ]; then
    # --one SCRATCH "TIER PATH": run one test in SCRATCH/NAME, print its line, and write
    # "STATUS WALL CPU NAME" to SCRATCH/NAME.res (STATUS ok, skip or FAIL:RC)
    scratch=$2; tt=${3%% *}; t=${3#* }
    name=${t##*/}; dir="$scratch/$name"
    mkdir -p "$dir"
    times >"$dir.times"; c0=$(cpu_of_times "$dir.times"); w0=$(now)
    case "$t" in
        *.sh) (cd "$dir" && exec sh "$t") >"$dir.log" 2>&1 ;;
        *)    (cd "$dir" && exec "$t") >"$dir.log" 2>&1 ;;
    esac
    rc=$?
    w1=$(now); times >"$dir.times"; c1=$(cpu_of_times "$dir.times")
    case $rc in 0) st=ok;; 77) st=skip;; *) st=FAIL:$rc;; esac
    line=$(awk -v n="$name" -v tt="$tt" -v st="$st" -v a="$w0" -v b="$w1" -v c="$c0" -v d="$c1" 'BEGIN {
        printf "%-4s %-28s %-5s %6.1f s  cpu %6.1f s", substr(st, 1, 4), n, tt, b - a, d - c }')
    case $st in
        skip)   line="$line: $(tail -n 1 "$dir.log")" ;;
        FAIL:*) line="$line (exit $rc)" ;;
    esac
    echo "$line"
    awk -v n="$name" -v st="$st" -v a="$w0" -v b="$w1" -v c="$c0" -v d="$c1" \
        'BEGIN { printf "%s %.2f %.2f %s\n", st, b - a, d - c, n }' >"$dir.res"
    exit 0
fi

tier=all
jobs=${MGC_TEST_JOBS:-$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)}
while [ $# -gt 0 ]; do
    case "$1" in
        --quick) tier=quick ;;
        --slow)  tier=slow ;;
        --all)   tier=all ;;
        -j)      jobs=${2:-}; shift ;;
        -j*)     jobs=${1#-j} ;;
        -*)      echo "usage: sh tests/run.sh [--quick | --slow | --all] [-j N] [NAME...]" >&2; exit 2 ;;
        *)       break ;;
    esac
    shift
done
case "$jobs" in ''|*[!0-9]*|0) echo "tests/run.sh: -j needs a number of jobs" >&2; exit 2;; esac

# tier_of TEST: slow or quick, from the marker in the first 10 lines of its source
tier_of() {
    case "$1" in
        *.sh) src=$1 ;;
        *)    src="$top/tests/unit/${1##*/}.c" ;;
    esac
    if [ -f "$src" ] && head -n 10 "$src" | grep -Eq '^(#|/\*) *tier: *slow( |\*|$)'; then
        echo slow
    else
        echo quick
    fi
}

scratch=$(mktemp -d "${TMPDIR:-/tmp}/mgc-tests.XXXXXX") || exit 2
: >"$scratch/.slow"; : >"$scratch/.quick"
other=0
for t in "$top"/build/tests/test_* "$top"/tests/e2e/*.sh; do
    [ -e "$t" ] || continue
    case "$t" in *.d|*.o) continue;; esac
    name=${t##*/}
    if [ $# -gt 0 ]; then
        want=0
        for n in "$@"; do case "$name" in *"$n"*) want=1;; esac; done
        [ $want -eq 1 ] || continue
    fi
    tt=$(tier_of "$t")
    if [ "$tier" != all ] && [ "$tt" != "$tier" ]; then other=$((other+1)); continue; fi
    echo "$tt $t" >>"$scratch/.$tt"
done
# the slow tier first, so that its long tests do not run alone at the end
cat "$scratch/.slow" "$scratch/.quick" >"$scratch/.list"

t_start=$(now); times >"$scratch/.times"; c_start=$(cpu_of_times "$scratch/.times")
# one line per test, each test a `sh run.sh --one` of its own, JOBS at a time
tr '\n' '\0' <"$scratch/.list" | xargs -0 -r -n 1 -P "$jobs" sh "$0" --one "$scratch"
t_end=$(now); times >"$scratch/.times"; c_end=$(cpu_of_times "$scratch/.times")

pass=0; fail=0; skip=0; failed=""
: >"$scratch/.res"
while read -r tt t; do
    name=${t##*/}
    if [ -f "$scratch/$name.res" ]; then cat "$scratch/$name.res" >>"$scratch/.res"
    else echo "FAIL:? 0 0 $name" >>"$scratch/.res"; fi
done <"$scratch/.list"
while read -r st w c name; do
    case $st in
        ok)   pass=$((pass+1)) ;;
        skip) skip=$((skip+1)) ;;
        *)    fail=$((fail+1)); failed="$failed $name"
              echo "---- $name (exit ${st#FAIL:}): the end of its log"
              tail -n 25 "$scratch/$name.log" 2>/dev/null | sed 's/^/     | /' ;;
    esac
done <"$scratch/.res"
awk -v a="$t_start" -v b="$t_end" -v c="$c_start" -v d="$c_end" -v tier="$tier" -v j="$jobs" \
    'BEGIN { printf "time (%s tier%s, %d at a time): %.1f s wall, %.1f s cpu (user + system)\n",
             tier, tier == "all" ? "s" : "", j, b - a, d - c }'
if [ -s "$scratch/.res" ]; then
    sort -k2,2 -rn "$scratch/.res" | head -n 5 |
        awk '{ s = s sprintf("%s%s %.1f s", NR > 1 ? ", " : "", $4, $2) } END { print "slowest: " s }'
fi
[ $other -gt 0 ] && [ "$tier" = quick ] && echo "not run: $other test(s) of the slow tier (make check runs every test)"
if [ $fail -eq 0 ]; then rm -rf "$scratch"; else echo "failed:$failed (logs in $scratch)"; fi
if [ $skip -gt 0 ]; then echo "$pass passed, $fail failed, $skip skipped"; else echo "$pass passed, $fail failed"; fi
[ $fail -eq 0 ]
