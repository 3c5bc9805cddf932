#!/bin/sh
# tests/e2e/language_copy.sh - docs/language.md, the language reference as the repository holds it
# (README and the sources cite it), is byte for byte the copy the team edits: ../shared/docs/
# language.md beside the repository's top (MGC_TOP); from a git worktree, beside its main checkout
# too. Skipped (exit 77) when there is no shared copy, as in a clone elsewhere. When they differ,
# the fix is `cp ../shared/docs/language.md docs/language.md` in a commit of its own.
set -u
top=${MGC_TOP:-$(cd "$(dirname "$0")/../.." && pwd)}
copy="$top/docs/language.md"
shared="$top/../shared/docs/language.md"
if [ ! -f "$shared" ] && command -v git >/dev/null 2>&1; then
    # a worktree (or build-asan/, a mirror inside one): the main checkout is the first worktree
    main=$(git -C "$top" worktree list --porcelain 2>/dev/null | sed -n '1s/^worktree //p')
    [ -n "$main" ] && shared="$main/../shared/docs/language.md"
fi
[ -f "$shared" ] || { echo "no shared copy of language.md beside the repository ($top/../shared/docs)"; exit 77; }
[ -f "$copy" ] || { echo "FAIL docs/language.md is missing (the shared copy is $shared)"; exit 1; }
if cmp -s "$shared" "$copy"; then
    echo "ok   docs/language.md is $shared, byte for byte ($(wc -l <"$copy") lines)"
    exit 0
fi
echo "FAIL docs/language.md differs from $shared:"
diff "$shared" "$copy" | head -20
echo "(cp $shared docs/language.md)"
exit 1
