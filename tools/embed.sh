#!/bin/sh
# tools/embed.sh FILE... - text files as C string constants on standard output: FILE a.b becomes
#   static const char rt_a_b[] = "...";
# (the drivers of NAME.py and NAME.m, runtime/, as build/rt_text.h)
set -e
for f in "$@"; do
    name=$(basename "$f" | sed 's/[^A-Za-z0-9]/_/g')
    printf 'static const char rt_%s[] =\n' "$name"
    sed -e 's/\\/\\\\/g' -e 's/"/\\"/g' -e 's/?/\\?/g' -e 's/^/    "/' -e 's/$/\\n"/' "$f"
    printf ';\n'
done
