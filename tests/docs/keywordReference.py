#!/usr/bin/env python3
"""docs/thermalDEMProperties.md against the code, both ways.

usage: keywordReference.py <repository> <listModels executable>

Fails when
- a keyword list of solvers/thermalDEMFoam/coupling/propertiesKeywords.C and the page's table
  of that dictionary differ: a name on one side only, or another unit or default;
- a model or a model coefficient of the library (listModels) and the page's model tables
  differ: a name on one side only, or another default or unit;
- the solver's sources read a keyword ("key" passed to get, getOrDefault, found, lookup,
  subDict, findDict, selectModel) that no table of the page lists;
- a table of the page for another file (controlDict, fvSolution, transportProperties, the
  boundary condition) lists a keyword the solver does not read.
"""
import re
import subprocess
import sys
from pathlib import Path

# Read by OpenFOAM's readTimeControls.H / createTimeControls.H, which the solver includes
# (checked below): the page explains what they do to the coupled steps.
TIME_CONTROLS = {"maxCo", "maxDeltaT"}
# Read by the solver from a file it writes itself, not a user's keyword.
INTERNAL = {"nParticles", "nextId", "dropped", "sources", "done", "carry", "drawn",
            "wallDropped", "deferredSource", "deferredX", "deferredD", "deferredTries"}

errors = []


def fail(msg):
    errors.append(msg)


# --- propertiesKeywords.C -------------------------------------------------------------------

def without_comments(source):
    """C++ source with its comments blanked, string literals kept."""
    return re.sub(r'"(?:\\.|[^"\\])*"|//[^\n]*|/\*.*?\*/',
                  lambda m: m.group(0) if m.group(0).startswith('"') else ' ', source, flags=re.S)


def items(body):
    """The comma-separated items of a brace list: nested lists as lists; an item of string
    literals only as one string (adjacent literals joined), anything else as ('expr', text)."""
    out, i = [], 0
    stack = [out]
    current = [[]]          # token lists of the item being read, per depth
    while i < len(body):
        c = body[i]
        if c == '"':
            j = i + 1
            while body[j] != '"':
                j += 2 if body[j] == '\\' else 1
            current[-1].append(('str', body[i + 1:j]))
            i = j + 1
            continue
        if c == '{':
            stack.append([])
            current.append([])
        elif c in ',}':
            toks = current[-1]
            if toks:
                stack[-1].append(finish(toks))
            current[-1] = []
            if c == '}':
                done = stack.pop()
                current.pop()
                current[-1].append(('list', done))
        elif not c.isspace():
            j = i
            while j < len(body) and body[j] not in '",{}' and not body[j].isspace():
                j += 1
            current[-1].append(('expr', body[i:j]))
            i = j
            continue
        i += 1
    if current[0]:
        out.append(finish(current[0]))
    return out


def finish(toks):
    if len(toks) == 1 and toks[0][0] == 'list':
        return toks[0][1]
    if all(t[0] == 'str' for t in toks):
        return ''.join(t[1] for t in toks)
    return ('expr', ' '.join(str(t[1]) for t in toks))


def keyword_lists(source, lib_defaults):
    """{dictionary: {keyword: (unit, default)}} of every keywordList in source."""
    source = without_comments(source)
    lists = {}
    for m in re.finditer(r'static const keywordList k\s*(\{.*?\n    \});', source, re.S):
        top = items(m.group(1))[0]
        name, entries = top[0], top[1]
        keys = {}
        for e in entries:
            key, unit, deflt = e[0], e[1], e[2]
            if isinstance(deflt, tuple):
                if key not in lib_defaults:
                    fail(f"propertiesKeywords.C: the default of {name} {key} is an "
                         f"expression ({deflt[1]}) that listModels does not print")
                    continue
                deflt = lib_defaults[key]
            keys[key] = (unit, deflt)
        lists[name] = keys
    return lists


# --- the library's models (listModels) ------------------------------------------------------

def library_models(exe):
    models, defaults = {}, {}
    for line in subprocess.run([exe], check=True, capture_output=True, text=True).stdout.splitlines():
        f = line.split(' ')
        if f[0] == 'model':
            models.setdefault(f[1], {})[f[2]] = {}
        elif f[0] == 'coeff':
            models[f[1]][f[2]][f[3]] = (f[4], ' '.join(f[5:]))
        elif f[0] == 'default':
            defaults[f[1]] = f[2]
    return models, defaults


# --- the page -------------------------------------------------------------------------------

def cells(row):
    parts = re.split(r'(?<!\\)\|', row.strip())[1:-1]
    return [p.strip().replace('\\|', '|') for p in parts]


def unquote(cell):
    m = re.fullmatch(r'`([^`]*)`', cell)
    return m.group(1) if m else None


def page_tables(text):
    """{section: [rows]} where section is the first `word` of the heading above each table
    (## or ###) and rows are the table's body rows as cell lists."""
    tables, section, header_seen = {}, None, False
    for line in text.splitlines():
        h = re.match(r'#{2,3} .*?`([^`]+)`', line)
        if h:
            section, header_seen = h.group(1), False
            continue
        if line.startswith('|') and section:
            c = cells(line)
            if not header_seen:
                header_seen = True      # the header row
                continue
            if all(re.fullmatch(r':?-+:?', x) for x in c):
                continue
            tables.setdefault(section, []).append(c)
        elif not line.startswith('|'):
            header_seen = False
    return tables


def shown_default(deflt):
    return {"": "required", "-": "none"}.get(deflt, f"`{deflt}`")


def check_keyword_tables(lists, tables):
    for dictionary, keys in lists.items():
        rows = tables.get(dictionary)
        if rows is None:
            fail(f"page: no table under a heading naming `{dictionary}`")
            continue
        page = {}
        for r in rows:
            key = unquote(r[0])
            if key is None or len(r) != 4:
                fail(f"page, {dictionary}: row {r} is not | `keyword` | unit | default | meaning |")
                continue
            page[key] = (r[1], r[2])
        for key in keys.keys() - page.keys():
            fail(f"page, {dictionary}: keyword {key} (propertiesKeywords.C) is not listed")
        for key in page.keys() - keys.keys():
            fail(f"page, {dictionary}: keyword {key} is listed but the code does not know it")
        for key in keys.keys() & page.keys():
            unit, deflt = keys[key]
            if unit and page[key][0] != unit:
                fail(f"page, {dictionary} {key}: unit '{page[key][0]}', the code: '{unit}'")
            if page[key][1] != shown_default(deflt):
                fail(f"page, {dictionary} {key}: default '{page[key][1]}', the code: "
                     f"'{shown_default(deflt)}'")


def check_model_tables(models, tables):
    for keyword, family in models.items():
        rows = tables.get(keyword)
        if rows is None:
            fail(f"page: no model table under a heading naming `{keyword}`")
            continue
        page = {}
        for r in rows:
            name = unquote(r[0])
            if name is None or len(r) != 3:
                fail(f"page, {keyword}: row {r} is not | `Model` | coefficients | meaning |")
                continue
            coeffs = {}
            for c in filter(None, (x.strip() for x in r[1].split(';'))):
                m = re.fullmatch(r'`(\w+)` (\S+) \[(.*)\]', c)
                if not m:
                    fail(f"page, {keyword} {name}: coefficient '{c}' is not `name` default [unit]")
                    continue
                coeffs[m.group(1)] = (m.group(2), m.group(3))
            page[name] = coeffs
        for name in family.keys() - page.keys():
            fail(f"page, {keyword}: model {name} (library) is not listed")
        for name in page.keys() - family.keys():
            fail(f"page, {keyword}: model {name} is listed but the library has no such model")
        for name in family.keys() & page.keys():
            if family[name] != page[name]:
                fail(f"page, {keyword} {name}: coefficients {page[name]}, the library: "
                     f"{family[name]}")


# --- what the solver reads ------------------------------------------------------------------

READ = re.compile(r'(?:\b(?:get|getOrDefault|found|lookup|subDict|findDict)(?:<[^<>()]*>)?'
                  r'|\bselectModel|\breadProperty|\breadOrDefault)\s*\(\s*(?:[^,()"]+,\s*)?"(\w+)"')


def solver_reads(solver):
    reads = {}
    for f in sorted(solver.rglob('*')):
        if f.suffix in ('.C', '.H') and f.name != 'propertiesKeywords.H':
            for m in READ.finditer(without_comments(f.read_text())):
                reads.setdefault(m.group(1), f.relative_to(solver.parent.parent))
    return reads


def main():
    repo, exe = Path(sys.argv[1]), sys.argv[2]
    solver = repo / 'solvers' / 'thermalDEMFoam'
    page_file = repo / 'docs' / 'thermalDEMProperties.md'
    models, lib_defaults = library_models(exe)
    lists = keyword_lists((solver / 'coupling' / 'propertiesKeywords.C').read_text(), lib_defaults)
    if len(lists) < 5:
        fail(f"propertiesKeywords.C: {len(lists)} keyword lists found, expected 5 or more")
    tables = page_tables(page_file.read_text())
    check_keyword_tables(lists, tables)
    check_model_tables(models, tables)

    listed = {unquote(r[0]) for rows in tables.values() for r in rows}
    coefficient_names = {c for fam in models.values() for m in fam.values() for c in m}
    reads = solver_reads(solver)
    for key, where in sorted(reads.items()):
        if key not in listed | coefficient_names | INTERNAL:
            fail(f"{where} reads keyword {key}, which the page does not list")
    main_source = (solver / 'thermalDEMFoam.C').read_text()
    if 'readTimeControls.H' not in main_source:
        fail("thermalDEMFoam.C no longer includes readTimeControls.H: revisit TIME_CONTROLS")
    known = reads.keys() | TIME_CONTROLS
    models_listed = {n for fam in models.values() for n in fam}
    other = [s for s in tables if s not in lists and s not in models]
    for section in other:
        for r in tables[section]:
            key = unquote(r[0])
            if key is not None and key not in known and key not in models_listed:
                fail(f"page, {section}: keyword {key} is listed but the solver does not read it")

    for e in errors:
        print("FAIL:", e)
    n_keys = sum(len(k) for k in lists.values())
    n_models = sum(len(f) for f in models.values())
    print(f"{n_keys} keywords in {len(lists)} lists, {n_models} models, {len(reads)} keywords "
          f"the solver reads; {len(errors)} differences")
    return 1 if errors else 0


if __name__ == '__main__':
    sys.exit(main())
