"""Read what thermalDEMFoam writes, for the case checks and the tutorials' plots.

Plain Python (no numpy needed): OpenFOAM ascii lists and fields, lagrangian clouds, and
postProcessing/thermalDEM/<t>/bed.dat.
"""
import os
import re


def _list_body(text):
    """The entries of the first OpenFOAM list in text: 'N ( ... )' (on one line or many) or
    'N{value}' (uniform). Entries are the strings inside the list, one per element."""
    m = re.search(r'(?m)(?:^|\s)(\d+)\s*([({])', text)
    n = int(m.group(1))
    if m.group(2) == '{':
        value = text[m.end():text.index('}', m.end())].strip()
        return n, [value] * n
    items, depth, cur = [], 1, ''
    i = m.end()
    while depth > 0:
        ch = text[i]
        i += 1
        if ch == '(':
            depth += 1
            if depth == 2:
                cur = ''
                continue
        elif ch == ')':
            depth -= 1
            if depth == 1:
                items.append(cur.strip())
                continue
            if depth == 0:
                break
        cur += ch
    if len(items) != n:  # scalars: whitespace separated inside the outer parentheses
        items = text[m.end():i - 1].split()
    return n, items


def read_list(path):
    """A list file (IOField, vectorField): floats, or tuples of floats for vectors."""
    with open(path) as f:
        text = f.read()
    text = text[text.index('}', text.index('FoamFile')) + 1:] if 'FoamFile' in text else text
    n, items = _list_body(text)
    out = []
    for it in items:
        it = it.strip('()')
        parts = it.split()
        if len(parts) == 1:
            out.append(float(parts[0]))
        else:
            out.append(tuple(float(p) for p in parts[:3]))
    if len(out) != n:
        raise ValueError('%s: expected %d entries, read %d' % (path, n, len(out)))
    return out


def read_positions(path):
    """lagrangian positions file: '(x y z) celli' per particle."""
    with open(path) as f:
        text = f.read()
    text = text[text.index('}', text.index('FoamFile')) + 1:]
    rows = re.findall(r'\(\s*([-\d.eE+]+)\s+([-\d.eE+]+)\s+([-\d.eE+]+)\s*\)\s*(-?\d+)', text)
    return [(float(a), float(b), float(c)) for a, b, c, _ in rows]


def read_internal_field(path):
    """internalField of a volField: list of floats or tuples."""
    with open(path) as f:
        text = f.read()
    i = text.index('internalField')
    head = text[i:text.index(';', i) + 1]
    if 'uniform' in head and 'nonuniform' not in head:
        v = head.split('uniform', 1)[1].strip(' ;()')
        parts = [float(p) for p in v.split()]
        return parts[0] if len(parts) == 1 else tuple(parts)
    n, items = _list_body(text[i:])
    out = []
    for it in items:
        parts = it.strip('()').split()
        out.append(float(parts[0]) if len(parts) == 1 else tuple(float(p) for p in parts))
    return out


def time_dirs(case):
    """Numeric time folders of a case, sorted."""
    out = []
    for d in os.listdir(case):
        try:
            out.append((float(d), d))
        except ValueError:
            pass
    return [d for _, d in sorted(out)]


def read_bed(case, start='0'):
    """postProcessing/thermalDEM/<start>/bed.dat as a dict of column name -> list."""
    path = os.path.join(case, 'postProcessing', 'thermalDEM', start, 'bed.dat')
    names, rows = None, []
    with open(path) as f:
        for line in f:
            if line.startswith('# time'):
                names = [w.split('[')[0] for w in line[2:].split()]
            elif line.strip() and not line.startswith('#'):
                rows.append([float(x) for x in line.split()])
    return {n: [r[k] for r in rows] for k, n in enumerate(names)}
