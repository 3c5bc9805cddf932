#!/bin/sh
# tests/fuzz/corpus.sh DIR - the fuzz seed corpus of the whole language, written into DIR (made
# empty first), one file per seed, named SOURCE__NAME.mg. Prints one line per source with its
# count, then `corpus: N seeds in DIR`.
#   inputs/*.mg                     the example scripts               inputs__
#   tests/errors/*.mg               one script per diagnostic         errors__
#   tests/fuzz/seeds, regress       fuzz seeds and past crashes       seeds__, regress__
#   tests/**/*.mg (the others)      scripts of the tests              tests__
#   tests/e2e/*.sh                  scripts written inline in the shell tests, as here-documents
#                                   `cat > NAME.mg <<'END' ... END`   e2e__TEST__NAME
#   language.md                     every code example (``` blocks) but command lines, transcripts
#                                   and output files, so new sections join by themselves  spec__LINE
# language.md is $MGC_TOP/docs/language.md, the repository's copy of the team's ($MGC_SPEC
# overrides). Used by make fuzz (tests/fuzz/run.sh) and the mutation test (tests/e2e/mutants.sh).
set -u
out=${1:?usage: corpus.sh DIR}
top=${MGC_TOP:-$(cd "$(dirname "$0")/../.." && pwd)}
spec=${MGC_SPEC:-}
if [ -z "$spec" ]; then
    [ -f "$top/docs/language.md" ] && spec="$top/docs/language.md"
fi
mkdir -p "$out" || exit 2
find "$out" -maxdepth 1 -type f -name '*.mg' -exec rm -f {} +

count() { ls "$out" | grep -c "^$1__" ; }
copy() {  # copy PREFIX FILE...
    p=$1; shift
    for f in "$@"; do
        [ -f "$f" ] && cp "$f" "$out/${p}__$(basename "$f")"
    done
}
copy inputs "$top"/inputs/*.mg
copy errors "$top"/tests/errors/*.mg
copy seeds "$top"/tests/fuzz/seeds/*.mg
copy regress "$top"/tests/fuzz/regress/*.mg
find -H "$top/tests" -name '*.mg' ! -path "$top/tests/errors/*" ! -path "$top/tests/fuzz/*" | sort |
while read -r f; do
    d=$(basename "$(dirname "$f")")
    cp "$f" "$out/tests__${d}_$(basename "$f")"
done

# here-documents of the shell tests that write a .mg file: `cat > X.mg <<'END'` (or <<END,
# <<-END) up to the line END; X may be quoted or a $variable (then the test's name and a number)
for t in "$top"/tests/e2e/*.sh; do
    awk -v out="$out" -v test="$(basename "$t" .sh)" '
        !inside && /cat *> *"?[^ ]*\.mg"? *<<-? *["'"'"']?[A-Za-z0-9_]+/ {
            line = $0
            name = line; sub(/^.*cat *> *"?/, "", name); sub(/"? *<<.*$/, "", name)
            gsub(/[^A-Za-z0-9_.-]/, "_", name); sub(/\.mg$/, "", name)
            end = line; sub(/^.*<<-? *["'"'"']?/, "", end); sub(/["'"'"'].*$/, "", end); sub(/[^A-Za-z0-9_].*$/, "", end)
            n++
            file = out "/e2e__" test "__" n "_" name ".mg"
            inside = 1; printf "" > file
            next
        }
        inside {
            t = $0; sub(/^\t+/, "", t)
            if (t == end) { inside = 0; close(file); next }
            print $0 > file
        }' "$t"
done

# the code examples of language.md: the lines between ``` fences, one seed per block, named by
# the line of its first fence; blocks that are command lines ($ or mgc), transcripts (->),
# output files (% FILE, File:) or a run-time message (NAME: error) are left out
if [ -n "$spec" ]; then
    awk -v out="$out" '
        /^```/ {
            if (!inside) { inside = 1; start = NR; n = 0; delete body; next }
            inside = 0
            first = ""
            for (i = 1; i <= n; i++) if (body[i] ~ /[^ ]/) { first = body[i]; break }
            if (first ~ /^ *(\$ |mgc |\.\/|-> |% FILE|File:|[A-Za-z]+: (error|note|warning))/ || first ~ /^ *\([0-9]+\)/) next
            if (n == 0) next
            file = sprintf("%s/spec__%04d.mg", out, start)
            for (i = 1; i <= n; i++) print body[i] > file
            close(file)
            next
        }
        inside { body[++n] = $0 }' "$spec"
else
    echo "corpus: language.md not found (MGC_SPEC, \$MGC_TOP/docs/language.md)" >&2
fi
for p in inputs errors seeds regress tests e2e spec; do
    printf '  %-8s %4d\n' "$p" "$(count $p)"
done
echo "corpus: $(ls "$out" | grep -c '\.mg$') seeds in $out"
