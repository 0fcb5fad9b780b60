"""Read what thermalDEMFoam writes, for the case checks and the tutorials' plots.

Plain Python (no numpy needed): OpenFOAM lists and fields, ascii or binary (writeFormat), the
lagrangian cloud's fields, and postProcessing/thermalDEM/<t>/bed.dat. (read_positions, the
cloud's own positions file, is ascii only; the checks read its exact centres, `position`.)
"""
import os
import re
import struct

# components of a binary list's element, by the element type its class or List<type> names
_COMPONENTS = {'scalar': 1, 'label': 1, 'vector': 3, 'sphericalTensor': 1, 'symmTensor': 6,
               'tensor': 9}


def _header(data):
    """(format, class, arch, end of the header) of a file's bytes; ascii without a header."""
    i = data.find(b'FoamFile')
    if i < 0:
        return 'ascii', '', '', 0
    j = data.index(b'}', i)
    head = data[i:j].decode('latin-1')

    def entry(key, default):
        m = re.search(r'\b%s\s+"?([^";]*)"?\s*;' % key, head)
        return m.group(1).strip() if m else default
    return entry('format', 'ascii'), entry('class', ''), entry('arch', ''), j + 1


def _binary_list(data, start, kind, arch):
    """The binary list 'N(bytes)' at or after start: floats, or tuples for vectors and tensors.
    kind: the element type; arch (header): sizes of label and scalar ('label=32;scalar=64')."""
    m = re.compile(rb'(\d+)\s*\(').search(data, start)
    n, k = int(m.group(1)), _COMPONENTS[kind]
    bits = dict(re.findall(r'(label|scalar)=(\d+)', arch))
    code = {'32': 'i', '64': 'q'}[bits.get('label', '32')] if kind == 'label' else \
        {'32': 'f', '64': 'd'}[bits.get('scalar', '64')]
    values = struct.unpack_from('<%d%s' % (n * k, code), data, m.end())
    if k == 1:
        return [float(v) for v in values]
    return [tuple(float(v) for v in values[i:i + k]) for i in range(0, n * k, k)]


def _kind(cls):
    """Element type of a field class: scalarField, vectorIOField, labelField -> scalar, ..."""
    m = re.match(r'(scalar|label|vector|sphericalTensor|symmTensor|tensor)', cls)
    return m.group(1) if m else 'scalar'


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
    with open(path, 'rb') as f:
        data = f.read()
    fmt, cls, arch, end = _header(data)
    if fmt == 'binary':
        return _binary_list(data, end, _kind(cls), arch)
    text = data.decode('latin-1')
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
    """internalField of a volField: list of floats or tuples (a float or tuple if uniform)."""
    with open(path, 'rb') as f:
        data = f.read()
    fmt, cls, arch, end = _header(data)
    i = data.index(b'internalField', end)
    m = re.compile(rb'internalField\s+nonuniform\s+List<(\w+)>').match(data, i)
    if fmt == 'binary' and m:
        return _binary_list(data, m.end(), m.group(1).decode(), arch)
    text = data.decode('latin-1')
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


def read_list_of_lists(path):
    """A list-of-lists field (labelFieldIOField, vectorFieldIOField, ...; ASCII), such as a
    particle's contact-history entries: a list per element, of floats or of float tuples."""
    with open(path, 'rb') as f:
        data = f.read()
    fmt, cls, arch, end = _header(data)
    if 'Compact' in cls:        # offsets, then all entries (thermalDEMFoam's own, any format)
        if fmt == 'binary':
            start = _binary_list(data, end, 'label', arch)
            m = re.compile(rb'(\d+)\s*\(').search(data, end)
            bits = dict(re.findall(r'(label|scalar)=(\d+)', arch))
            after = m.end() + len(start) * int(bits.get('label', '32')) // 8 + 1
            entries = _binary_list(data, after, _kind(cls), arch)
        else:
            text = data.decode('latin-1')[end:]
            n, items = _list_body(text)
            start = [float(x) for x in items]
            rest = text[text.index(')', re.search(r'(?m)(?:^|\s)\d+\s*\(', text).end()) + 1:]
            n, items = _list_body(rest)
            entries = [tuple(float(x) for x in it.strip('()').split()) if '(' in it or
                       len(it.split()) > 1 else float(it) for it in items]
        start = [int(x) for x in start]
        return [entries[start[i]:start[i + 1]] for i in range(len(start) - 1)]
    if fmt == 'binary':
        raise ValueError('%s: binary lists of lists are read in the compact form only' % path)
    text = data.decode('latin-1')
    text = text[text.index('}', text.index('FoamFile')) + 1:] if 'FoamFile' in text else text
    m = re.search(r'(?m)(?:^|\s)(\d+)\s*\(', text)
    n, i, out = int(m.group(1)), m.end(), []
    inner = re.compile(r'\s*(\d+)\s*([({])')
    while len(out) < n:
        e = inner.match(text, i)
        k = int(e.group(1))
        if e.group(2) == '{':
            j = text.index('}', e.end())
            v = text[e.end():j].strip().strip('()').split()
            out.append([tuple(float(x) for x in v) if len(v) > 1 else float(v[0])] * k)
            i = j + 1
            continue
        depth, j = 1, e.end()
        while depth:
            depth += {'(': 1, ')': -1}.get(text[j], 0)
            j += 1
        body = text[e.end():j - 1]
        if '(' in body:
            items = [tuple(float(x) for x in t.split())
                     for t in re.findall(r'\(([^()]*)\)', body)]
        else:
            items = [float(x) for x in body.split()]
        if len(items) != k:
            raise ValueError('%s: entry %d: expected %d items, read %d'
                             % (path, len(out), k, len(items)))
        out.append(items)
        i = j
    return out
