#!/usr/bin/python3
"""tests/fuzz/spec_words.py - the statements, commands and functions of language.md's tables.

  spec_words.py SPEC list            every word: section, tag (CORE/LATER), kind, word
  spec_words.py SPEC coverage DIR    which of them the seed scripts in DIR use (tests/fuzz/corpus.sh)
  spec_words.py SPEC dict [DICT]     libFuzzer dictionary entries for the words DICT lacks

The words come from the first column of the tables whose header is Statement, Form, Call,
Command or Function (sections 1 to 11): of each `code` span, a method's name (`B.RotateX( A, q )`
gives RotateX), else its leading name (`NewtonianFrame N`, `Dt( expr )`); in the function
table every name of the span (`sin cos tan`). Then the commands the text names outside the
tables: a capitalised `Name(` in a code span or block (GetDynamicsKane, SolveSetInput), and a
statement keyword that starts a line of a code block (Input, Output, ODE). A word is covered when a seed uses it outside
comments, as a whole word, case ignored (statement keywords) or followed by `(` (calls).
"""
import os
import re
import sys

KEYWORDS = {'Input', 'Output', 'OutputPlot', 'ODE', 'Save', 'Quit', 'Animate', 'Echo'}
TABLES = ('Statement', 'Form', 'Call', 'Command', 'Function')
IDENT = re.compile(r'[A-Za-z][A-Za-z0-9_]*')
SKIP = {'expr', 'name', 'x', 'v', 'a', 'b', 'eqs', 'configuration', 'then', 'and', 'also', 'or',
        'the', 'other', 'two', 'point', 'forms', 'synonyms', 'Roll', 'Gear', 'X', 'P', 'B', 'D', 'A',
        'Pivot', 'Tip', 'Ci', 'Cj', 'Ck', 'System'}   # names of the examples, rotation matrices C1 C2 C3


def words(spec):
    """[(section, tag, kind, word)], in the order of the document, each word once"""
    out, seen = [], set()
    section, header = '', None
    for line in open(spec, encoding='utf-8'):
        m = re.match(r'#+\s+(\d+(?:\.\d+)*)\.?\s', line)
        if m:
            section = m.group(1)
        if not line.startswith('|'):
            header = None
            continue
        cells = [c.strip() for c in line.strip().strip('|').split('|')]
        if header is None:
            header = cells[0]
            continue
        if header not in TABLES or set(cells[0]) <= set('-: ') or not section[:1].isdigit():
            continue
        if section.split('.')[0] == '0' or section.startswith('12'):
            continue
        tag = 'LATER' if 'LATER' in line else 'CORE'
        for span in re.findall(r'`([^`]+)`', cells[0]):
            found = []
            if header == 'Function':
                found = [(w, 'call') for w in IDENT.findall(span)]
            else:
                m = re.search(r'\.\s*([A-Za-z][A-Za-z0-9]*)\s*\(', span)
                if m:
                    found = [(m.group(1), 'call')]
                else:
                    m = IDENT.match(span.strip())
                    if m:
                        rest = span.strip()[m.end():].lstrip()
                        found = [(m.group(0), 'call' if rest.startswith('(') else 'word')]
            for w, kind in found:
                if w in SKIP or len(w) < 2:
                    continue
                if w.lower() not in seen:
                    seen.add(w.lower())
                    out.append((section, tag, kind, w))
    # then the commands named in the text: `Name(` or `.Name(` in a code span or a code block
    # (GetDynamicsKane, Input, SolveSetInput, SetUnitSystem, Expand, ...), and the first word
    # of each line of the code blocks that is a statement keyword (Input, Output, ODE)
    section, block = '', False
    for line in open(spec, encoding='utf-8'):
        m = re.match(r'#+\s+(\d+(?:\.\d+)*)\.?\s', line)
        if m:
            section = m.group(1)
        if line.startswith('```'):
            block = not block
            continue
        if not section[:1].isdigit() or section.split('.')[0] == '0' or section.startswith('12'):
            continue
        spans = [line] if block else re.findall(r'`([^`]+)`', line)
        tag = 'LATER' if 'LATER' in line else 'CORE'
        for span in spans:
            span = span.split('%', 1)[0]
            found = re.findall(r'(?<![A-Za-z0-9_>])([A-Z][A-Za-z0-9]*)\s*\(', span)
            if block:
                m = re.match(r'\s*([A-Z][A-Za-z]*)\s', span)
                if m and m.group(1) in KEYWORDS:
                    found.append(m.group(1))
            for w in found:
                if w in SKIP or len(w) < 2 or w.lower() in seen or w.upper() == w:
                    continue
                seen.add(w.lower())
                out.append((section, tag, 'call' if re.search(re.escape(w) + r'\s*\(', span) else 'word', w))
    return out


def strip_comments(text):
    return '\n'.join(l.split('%', 1)[0] for l in text.splitlines())


def covered(word, kind, texts):
    if kind == 'call':
        pat = re.compile(r'(?<![A-Za-z0-9_])' + re.escape(word) + r'\s*\(', re.I)
    else:
        pat = re.compile(r'(?<![A-Za-z0-9_])' + re.escape(word) + r'(?![A-Za-z0-9_])', re.I)
    return [name for name, t in texts if pat.search(t)]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    spec, mode = sys.argv[1], sys.argv[2]
    ws = words(spec)
    if mode == 'list':
        for s, tag, kind, w in ws:
            print('%-6s %-5s %-4s %s' % (s, tag, kind, w))
    elif mode == 'coverage':
        d = sys.argv[3]
        texts = []
        for f in sorted(os.listdir(d)):
            with open(os.path.join(d, f), encoding='utf-8', errors='replace') as fh:
                texts.append((f, strip_comments(fh.read())))
        n = {'CORE': [0, 0], 'LATER': [0, 0]}
        missing = []
        for s, tag, kind, w in ws:
            c = covered(w, kind, texts)
            n[tag][1] += 1
            if c:
                n[tag][0] += 1
            else:
                missing.append('%s %s%s' % (s, w, ' (LATER)' if tag == 'LATER' else ''))
            print('%-6s %-5s %-32s %4d seeds%s' % (s, tag, w + ('(' if kind == 'call' else ''), len(c),
                                                  '' if c else '   <- not covered'))
        print('coverage: %d of %d CORE words of language.md\'s tables in %d seeds, %d of %d LATER'
              % (n['CORE'][0], n['CORE'][1], len(texts), n['LATER'][0], n['LATER'][1]))
        if missing:
            print('not covered: ' + ', '.join(missing))
    elif mode == 'dict':
        have = set()
        if len(sys.argv) > 3:
            for line in open(sys.argv[3], encoding='utf-8'):
                m = re.match(r'\s*"(.*)"\s*$', line)
                if m:
                    have.add(m.group(1))
        for s, tag, kind, w in ws:
            for e in ([w + '('] if kind == 'call' else [w]):
                if e not in have:
                    print('"%s"' % e)
                    have.add(e)
    else:
        sys.exit(__doc__)


if __name__ == '__main__':
    main()
