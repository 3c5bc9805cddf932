#!/bin/sh
# tests/gen/reduce.sh - makes a failing script smaller, the way C-Reduce makes a C file smaller:
# removes chunks of lines (halving the chunk size down to one line) and then arguments of
# calls, keeping each removal after which TEST still succeeds.
#   sh tests/gen/reduce.sh SCRIPT.mg 'TEST' > small.mg
# TEST is a shell command run in a scratch directory holding the candidate as in.mg; it succeeds
# (exit 0) when the candidate still shows the failure, for example
#   'mgc --no-build in.mg >/dev/null 2>&1; [ $? -eq 139 ]'
set -u
src=$1; test=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/mgc-reduce.XXXXXX")
cp "$src" "$work/cur"
ok() {  # does the candidate $work/try still fail?
    rm -rf "$work/t" && mkdir "$work/t" && cp "$work/try" "$work/t/in.mg"
    (cd "$work/t" && sh -c "$test") >/dev/null 2>&1
}
cp "$work/cur" "$work/try"
ok || { echo "reduce: the script does not fail the test" >&2; rm -rf "$work"; exit 1; }
n=$(wc -l <"$work/cur")
chunk=$(( n / 2 )); [ $chunk -lt 1 ] && chunk=1
while :; do
    changed=0
    i=1
    while [ $i -le "$(wc -l <"$work/cur")" ]; do
        awk -v a=$i -v b=$((i + chunk - 1)) 'NR < a || NR > b' "$work/cur" >"$work/try"
        if ok; then cp "$work/try" "$work/cur"; changed=1; else i=$((i + chunk)); fi
    done
    if [ $chunk -gt 1 ]; then chunk=$((chunk / 2)); elif [ $changed -eq 0 ]; then break; fi
done
# the arguments of calls: drop one `, ARG` at a time (commas at depth 1 of a line)
pass=0
while [ $pass -lt 3 ]; do
    pass=$((pass + 1)); changed=0
    nl=$(wc -l <"$work/cur")
    l=1
    while [ $l -le "$nl" ]; do
        k=1
        while :; do
            awk -v L=$l -v K=$k 'NR != L { print; next }
                { s = $0; d = 0; c = 0; out = ""; skip = 0
                  for (i = 1; i <= length(s); i++) {
                      ch = substr(s, i, 1)
                      if (ch == "(" || ch == "[") d++
                      if (ch == ")" || ch == "]") { if (skip && d == 1) skip = 0; d-- }
                      if (ch == "," && d == 1) { c++; if (c == K) { skip = 1; continue } else if (skip) skip = 0 }
                      if (!skip) out = out ch
                  }
                  print out; if (c < K) exit 3 }' "$work/cur" >"$work/try"
            [ $? -eq 3 ] && break
            if ok; then cp "$work/try" "$work/cur"; changed=1; else k=$((k + 1)); fi
        done
        l=$((l + 1))
    done
    [ $changed -eq 0 ] && break
done
cat "$work/cur"
rm -rf "$work"
