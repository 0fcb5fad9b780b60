"""Per-kind statistics of the written clouds of a binaryBedHeating run (shared by plot.py
and check.py): for every written time, each kind's number, mean height [m] and mean
temperature [K] (number means)."""
import glob
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
# foamio.py from the project this tutorial is in, else (a copied case) from the one whose
# etc/bashrc was sourced (THERMALDEM_PROJECT)
project = os.path.join(here, '..', '..')
if not os.path.isfile(os.path.join(project, 'tutorials', 'scripts', 'foamio.py')):
    project = os.environ.get('THERMALDEM_PROJECT', project)
sys.path.insert(0, os.path.join(project, 'tutorials', 'scripts'))
try:
    import foamio  # noqa: E402
except ImportError:
    sys.exit('binaryBedHeating: no foamio.py; in a copied case, source <thermalDEMFoam>/etc/bashrc first')

def kinds(case, t):
    """The kind names in index order, from the marker the solver writes with each cloud
    (<t>/uniform/thermalDEMCloud: kinds (...)); None if there is none."""
    marker = os.path.join(case, t, 'uniform', 'thermalDEMCloud')
    if not os.path.isfile(marker):
        return None
    m = re.search(r'\bkinds\s+(?:\d+\s*)?\(([^)]*)\)', open(marker).read())
    return m.group(1).split() if m else None


def species(case):
    """{kind: {'time': [...], 'n': [...], 'height': [...], 'T': [...]}} over the written times,
    for every kind the written clouds name (a kind with no particle at a time: n 0, nan)."""
    out = {}
    for t in foamio.time_dirs(case):
        cloud = os.path.join(case, t, 'lagrangian', 'thermalDEMCloud')
        names = kinds(case, t)
        if names is None or not os.path.isfile(os.path.join(cloud, 'kind')):
            continue
        kind = [int(k) for k in foamio.read_list(os.path.join(cloud, 'kind'))]
        x = foamio.read_list(os.path.join(cloud, 'position'))
        T = foamio.read_list(os.path.join(cloud, 'T'))
        for k, name in enumerate(names):
            z = [p[2] for p, kk in zip(x, kind) if kk == k]
            Tk = [v for v, kk in zip(T, kind) if kk == k]
            s = out.setdefault(name, {'time': [], 'n': [], 'height': [], 'T': []})
            s['time'].append(float(t))
            s['n'].append(len(z))
            s['height'].append(sum(z) / len(z) if z else float('nan'))
            s['T'].append(sum(Tk) / len(Tk) if Tk else float('nan'))
    return out


def injected(case):
    """{kind name: time of its first injected particle} from postProcessing/injection/*/
    injected.dat (time id kind ...), named by the last written marker's kinds."""
    first = {}
    for path in glob.glob(os.path.join(case, 'postProcessing', 'injection', '*', 'injected.dat')):
        for line in open(path):
            f = line.split()
            if f and not f[0].startswith('#'):
                k = int(f[2])
                first[k] = min(first.get(k, float('inf')), float(f[0]))
    names = None
    for t in foamio.time_dirs(case):
        names = kinds(case, t) or names
    return {names[k] if names and k < len(names) else str(k): t for k, t in first.items()}
