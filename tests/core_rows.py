# tests/core_rows.py - the CORE rows of language.md (read by tests/e2e/core_checklist.sh): the rows
# of every table whose Tag column says CORE, and every row of the tables in a section whose
# heading, or a heading above it, says [CORE] (not below a [LATER] one). A row is named by its
# section number and its key: its first cell, or its second when the first is empty or a number
# (the precedence levels of 0.6, the continuation rows of 9.3's unit table).
import re

def core_rows(text):
    lines = text.split('\n')
    sec = []        # (level, title) of the headings above
    rows = []
    def core():
        return not any('[LATER]' in t for _, t in sec) and any('[CORE]' in t for _, t in sec)
    def number():
        for _, t in reversed(sec):
            m = re.match(r'(\d+(\.\d+)*)', t)
            if m:
                return m.group(1)
        return '-'
    i = 0
    while i < len(lines):
        l = lines[i]
        m = re.match(r'^(#+) (.*)', l)
        if m:
            while sec and sec[-1][0] >= len(m.group(1)):
                sec.pop()
            sec.append((len(m.group(1)), m.group(2)))
        elif l.startswith('|') and i + 1 < len(lines) and re.match(r'^\|[-| :]+\|\s*$', lines[i + 1]):
            head = [c.strip() for c in l.strip().strip('|').split('|')]
            tag = head.index('Tag') if 'Tag' in head else -1
            i += 2
            while i < len(lines) and lines[i].startswith('|'):
                cells = [c.strip() for c in lines[i].strip().strip('|').split('|')]
                if (tag >= 0 and tag < len(cells) and 'CORE' in cells[tag]) or (tag < 0 and core()):
                    key = cells[0]
                    if (not key or key.isdigit()) and len(cells) > 1:
                        key = cells[1]
                    rows.append((number(), key, ' | '.join(cells)))
                i += 1
            continue
        i += 1
    return rows
