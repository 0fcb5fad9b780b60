"""Readers shared by plot.py and check.py: bed.dat (via the project's foamio.py), the
surfaceFieldValue outputs, and the last lagrangian output of a case."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts'))
import foamio  # noqa: E402,F401

read_bed = foamio.read_bed
time_dirs = foamio.time_dirs


def surface_average(case, name):
    """postProcessing/<name>/0/surfaceFieldValue.dat: (times, values)."""
    path = os.path.join(case, 'postProcessing', name, '0', 'surfaceFieldValue.dat')
    t, v = [], []
    with open(path) as f:
        for line in f:
            if line.startswith('#') or not line.strip():
                continue
            a, b = line.split()[:2]
            t.append(float(a))
            v.append(float(b))
    return t, v


def outlet_temperature(case):
    return surface_average(case, 'outletT')


def last_cloud(case, cloud='thermalDEMCloud'):
    """(time name, positions, T) of the last time folder with a lagrangian cloud."""
    for d in reversed(time_dirs(case)):
        path = os.path.join(case, d, 'lagrangian', cloud)
        if os.path.isfile(os.path.join(path, 'positions')):
            return (d, foamio.read_positions(os.path.join(path, 'positions')),
                    foamio.read_list(os.path.join(path, 'T')))
    raise SystemExit('no lagrangian/%s in any time folder of %s' % (cloud, case))
