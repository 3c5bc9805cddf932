#!/bin/sh
# tests/e2e/core_checklist.sh - the checklist of CORE rows (tests/core_checklist.txt) covers every
# CORE row of language.md, read from the spec itself ($MGC_TOP/../shared/docs/language.md, else
# /work/shared/docs/language.md): a row without a line fails, a line whose NAME is not in its row or
# not in its script fails, a script that no test runs fails, a line for a row that is gone fails.
set -u
top=${MGC_TOP:-$(cd "$(dirname "$0")/../.." && pwd)}
spec="$top/../shared/docs/language.md"
[ -f "$spec" ] || spec=/work/shared/docs/language.md
[ -f "$spec" ] || { echo "language.md not found"; exit 77; }
[ -x /usr/bin/python3 ] || { echo "no /usr/bin/python3"; exit 77; }
/usr/bin/python3 - "$top" "$spec" <<'PY'
import os, re, sys, glob
top, spec = sys.argv[1], sys.argv[2]
exec(open(os.path.join(top, 'tests', 'core_rows.py')).read())
rows = core_rows(open(spec, encoding='utf-8').read())
lines = {}
for l in open(os.path.join(top, 'tests', 'core_checklist.txt'), encoding='utf-8'):
    if l.startswith('#') or not l.strip():
        continue
    f = l.rstrip('\n').split('\t')
    if len(f) != 4:
        print('FAIL: bad line: ' + l.rstrip()); sys.exit(1)
    lines.setdefault((f[0], f[1]), []).append((f[2], f[3]))
runners = ''.join(open(p, errors='replace').read() for p in glob.glob(os.path.join(top, 'tests', 'e2e', '*.sh')))
fail = 0
seen = set()
for sec, key, text in rows:
    entries = lines.get((sec, key))
    if not entries:
        print('FAIL: no script for %s %s' % (sec, key)); fail = 1; continue
    seen.add((sec, key))
    name, script = entries[0]
    path = os.path.join(top, script)
    if name not in text:
        print('FAIL: %s %s: %r is not in the row' % (sec, key, name)); fail = 1; continue
    if not os.path.isfile(path):
        print('FAIL: %s %s: no file %s' % (sec, key, script)); fail = 1; continue
    body = open(path, errors='replace').read()
    found = re.search(r'(?<!\w)' + re.escape(name) + r'(?!\w)', body, re.I) if re.fullmatch(r'\w{1,3}', name) else name.lower() in body.lower()
    if not found:
        print('FAIL: %s %s: %s does not contain %r' % (sec, key, script, name)); fail = 1; continue
    d = script.split('/')[:2]
    run = d in (['tests', 'e2e'], ['tests', 'unit'], ['tests', 'errors'], ['tests', 'scripts']) or os.path.basename(script) in runners
    if not run:
        print('FAIL: %s %s: no test runs %s' % (sec, key, script)); fail = 1
for k in lines:
    if k not in seen:
        print('FAIL: the checklist names a row that language.md no longer has: %s %s' % k); fail = 1
print('CORE rows of language.md: %d, with a script: %d' % (len(rows), len(seen)))
sys.exit(fail)
PY
