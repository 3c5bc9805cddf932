#!/bin/sh
# tests/run.sh - runs every unit test binary (build/tests/test_*) and every
# end-to-end script (tests/e2e/*.sh), each in a fresh scratch directory.
# A test passes with exit 0, is skipped with exit 77, fails otherwise.
# Ends with the summary line "N passed, M failed[, K skipped]".
top=$(cd "$(dirname "$0")/.." && pwd)
export MGC_TOP="$top" MGC="$top/mgc"
pass=0; fail=0; skip=0; failed=""
scratch=$(mktemp -d "${TMPDIR:-/tmp}/mgc-tests.XXXXXX")
only="$1"
for t in "$top"/build/tests/test_* "$top"/tests/e2e/*.sh; do
    [ -e "$t" ] || continue
    case "$t" in *.d) continue;; esac
    name=$(basename "$t")
    [ -n "$only" ] && case "$name" in *"$only"*) ;; *) continue;; esac
    dir="$scratch/$name"; mkdir -p "$dir"
    case "$t" in
        *.sh) (cd "$dir" && sh "$t") >"$dir/log" 2>&1 ;;
        *)    (cd "$dir" && "$t") >"$dir/log" 2>&1 ;;
    esac
    rc=$?
    if [ $rc -eq 0 ]; then pass=$((pass+1)); echo "ok   $name"
    elif [ $rc -eq 77 ]; then skip=$((skip+1)); echo "skip $name: $(tail -1 "$dir/log")"
    else fail=$((fail+1)); failed="$failed $name"; echo "FAIL $name (exit $rc)"; sed 's/^/     | /' "$dir/log" | tail -25
    fi
done
[ $fail -eq 0 ] && rm -rf "$scratch"
[ -n "$failed" ] && echo "failed:$failed"
if [ $skip -gt 0 ]; then echo "$pass passed, $fail failed, $skip skipped"; else echo "$pass passed, $fail failed"; fi
[ $fail -eq 0 ]
