"""Per-kind statistics of the written clouds of a binaryBedHeating run (shared by plot.py
and check.py): for every written time, each kind's number, mean height [m] and mean
temperature [K] (number means)."""
import os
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

KINDS = ('small', 'large', 'fines')     # the order of particles {} in constant/thermalDEMProperties


def species(case):
    """{kind: {'time': [...], 'n': [...], 'height': [...], 'T': [...]}} over the written times."""
    out = {k: {'time': [], 'n': [], 'height': [], 'T': []} for k in KINDS}
    for t in foamio.time_dirs(case):
        cloud = os.path.join(case, t, 'lagrangian', 'thermalDEMCloud')
        if not os.path.isfile(os.path.join(cloud, 'kind')):
            continue
        kind = [int(k) for k in foamio.read_list(os.path.join(cloud, 'kind'))]
        x = foamio.read_list(os.path.join(cloud, 'position'))
        T = foamio.read_list(os.path.join(cloud, 'T'))
        for k, name in enumerate(KINDS):
            z = [p[2] for p, kk in zip(x, kind) if kk == k]
            Tk = [v for v, kk in zip(T, kind) if kk == k]
            s = out[name]
            s['time'].append(float(t))
            s['n'].append(len(z))
            s['height'].append(sum(z) / len(z) if z else float('nan'))
            s['T'].append(sum(Tk) / len(Tk) if Tk else float('nan'))
    return out
