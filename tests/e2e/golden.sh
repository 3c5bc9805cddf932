#!/bin/sh
# Regenerating generated/NAME.c from inputs/NAME.mg gives the committed file byte for byte,
# whatever directory and path spelling mgc is run with.
set -u
fail=0
for g in "$MGC_TOP"/generated/*.c; do
    name=$(basename "$g" .c)
    src="$MGC_TOP/inputs/$name.mg"
    [ -f "$src" ] || { echo "no inputs/$name.mg for $g"; fail=1; continue; }
    mkdir -p a b
    (cd a && "$MGC" --no-build "$src") || { echo "mgc failed on $src"; fail=1; continue; }
    cp "$src" b/ && (cd b && "$MGC" --no-build "./$name.mg") || { fail=1; continue; }
    if ! cmp -s "a/$name.c" "$g"; then echo "generated/$name.c is stale:"; diff "$g" "a/$name.c" | head -20; fail=1; fi
    if ! cmp -s "b/$name.c" "$g"; then echo "$name.c depends on how the path was typed"; fail=1; fi
    echo "golden $name.c: ok"
done
exit $fail
