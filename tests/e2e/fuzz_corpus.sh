#!/bin/sh
# tests/e2e/fuzz_corpus.sh - the fuzz seed corpus covers the whole language (issue 16):
# tests/fuzz/corpus.sh collects seeds from every source it names, every statement, command
# and function of language.md's tables should be in tests/fuzz/mgc.dict and every CORE one used
# by some seed (tests/fuzz/spec_words.sh prints the coverage): a gap there is a note, not a
# failure, so that a new section of language.md does not stop everyone's make test; add the
# words (spec_words.sh SPEC dict mgc.dict) and a seed to tests/fuzz/seeds/. The spec is
# docs/language.md (the repository's copy); its part is skipped without it.
set -u
. "$(dirname "$0")/lib/common.sh"
sh "$top/tests/fuzz/corpus.sh" corpus >corpus.log 2>&1
check "corpus.sh: exit 0" test $? -eq 0
cat corpus.log
for p in inputs errors seeds regress tests e2e; do
    check "corpus: seeds from $p" sh -c "ls corpus | grep -q '^${p}__'"
done
check "corpus: a here-document of the shell tests (run_limits.sh's pend.mg) is a seed" \
    test -f corpus/e2e__run_limits__1_pend.mg
check "corpus: an e2e seed is the here-document, without its delimiter" \
    sh -c '! grep -q "^EOF2\$" corpus/e2e__run_limits__1_pend.mg && grep -q "^ODE() pend\$" corpus/e2e__run_limits__1_pend.mg'
spec="$top/docs/language.md"
if [ ! -f "$spec" ]; then
    echo "no language.md: the spec's part is skipped"
    exit $fail
fi
check "corpus: code examples of language.md" sh -c "ls corpus | grep -q '^spec__'"
check "corpus: language.md's command lines and output files are left out" \
    sh -c '! grep -l "^mgc \|^% FILE:" corpus/spec__* >/dev/null 2>&1'
sh "$top/tests/fuzz/spec_words.sh" "$spec" dict "$top/tests/fuzz/mgc.dict" >missing.txt
[ -s missing.txt ] && echo "note: mgc.dict lacks $(tr '\n' ' ' <missing.txt)"
sh "$top/tests/fuzz/spec_words.sh" "$spec" coverage corpus >coverage.txt
check "spec_words.sh coverage: exit 0" test $? -eq 0
tail -2 coverage.txt
grep "^coverage:" coverage.txt | awk '{ exit !($2 == $4) }' ||
    echo "note: some CORE words of language.md's tables are in no seed (above)"
exit $fail
