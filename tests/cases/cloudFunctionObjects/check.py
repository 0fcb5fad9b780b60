#!/usr/bin/env python3
"""What OpenFOAM's cloudInfo and vtkCloud wrote of the solver's cloud (run.sh).

cloudInfo, one row a step: the parcel count must be the case's particle count (each particle
is one parcel), the mass N rho pi d^3/6 and Dmax = D10 = D32 = d (one size), to 1e-5 relative
(the file holds 6 or more digits). vtkCloud, at each write time: a .vtp of N points whose id,
T and position are the particles' as the solver wrote them in <time>/lagrangian/ (matched
by id; 1e-6 relative, the .vtp holds float32), listed in the .vtp.series.
"""
import glob
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', '..', '..', 'tutorials', 'scripts'))
import foamio

case = sys.argv[1]
cloud = 'thermalDEMCloud'
failures = []


def close(a, b, rel):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)


props = open(os.path.join(case, 'constant', 'thermalDEMProperties')).read()
rho = float(re.search(r'\brho\s+([-\d.eE+]+);', props).group(1))
d = float(re.search(r'(?m)^\s*d\s+([-\d.eE+]+);', props).group(1))
n = len(foamio.read_list(os.path.join(case, 'constant', 'particlePositions')))
mass = n * rho * math.pi / 6 * d**3

# cloudInfo
dat = os.path.join(case, 'postProcessing', 'cloudInfo1', '0', cloud + '.dat')
rows = [[float(x) for x in line.split()] for line in open(dat)
        if line.strip() and not line.startswith('#')] if os.path.isfile(dat) else []
print('cloudInfo: %d rows; last: %s' % (len(rows), rows[-1] if rows else None))
if len(rows) != 4:
    failures.append('cloudInfo wrote %d rows, expected one a step (4)' % len(rows))
for t, nParcels, m, Dmax, D10, D32 in rows:
    if nParcels != n:
        failures.append('cloudInfo at %g: %d parcels, the case has %d' % (t, nParcels, n))
    if not close(m, mass, 1e-5):
        failures.append('cloudInfo at %g: mass %.6g kg, expected %.6g' % (t, m, mass))
    for name, v in (('Dmax', Dmax), ('D10', D10), ('D32', D32)):
        if not close(v, d, 1e-5):
            failures.append('cloudInfo at %g: %s %g, expected d = %g' % (t, name, v, d))


# vtkCloud
def data_arrays(vtp):
    piece = ET.parse(vtp).getroot().find('PolyData/Piece')
    arrays = {}
    for a in piece.iter('DataArray'):
        values = [float(x) for x in (a.text or '').split()]
        k = int(a.get('NumberOfComponents', '1'))
        arrays[a.get('Name') or 'Points'] = \
            values if k == 1 else [tuple(values[i:i + k]) for i in range(0, len(values), k)]
    return int(piece.get('NumberOfPoints')), arrays


def written(time, field):
    dirs = sorted(glob.glob(os.path.join(case, 'processor*'))) or [case]
    out = []
    for p in dirs:
        f = os.path.join(p, time, 'lagrangian', cloud, field)
        if os.path.isfile(f):
            out += foamio.read_list(f)
    return out


out = os.path.join(case, 'postProcessing', 'vtkCloud1')
series = os.path.join(out, cloud + '.vtp.series')
series = open(series).read() if os.path.isfile(series) else ''
for time, index in (('0.002', 2), ('0.004', 4)):
    vtp = os.path.join(out, '%s_%08d.vtp' % (cloud, index))
    if not os.path.isfile(vtp):
        failures.append('vtkCloud wrote no %s' % os.path.basename(vtp))
        continue
    if os.path.basename(vtp) not in series:
        failures.append('%s is not in the .vtp.series' % os.path.basename(vtp))
    points, arrays = data_arrays(vtp)
    print('vtkCloud at %s: %d points, arrays %s' % (time, points, sorted(arrays)))
    if points != n:
        failures.append('vtkCloud at %s: %d points, the case has %d' % (time, points, n))
        continue
    byId = {int(i): k for k, i in enumerate(arrays['id'])}
    ids = [int(i) for i in written(time, 'id')]
    T, x = written(time, 'T'), written(time, 'position')
    if sorted(byId) != sorted(ids):
        failures.append('vtkCloud at %s: ids differ from the written cloud' % time)
        continue
    worst = 0
    for i, Ti, xi in zip(ids, T, x):
        k = byId[i]
        worst = max(worst, abs(arrays['T'][k] - Ti) / Ti,
                    max(abs(a - b) / max(abs(b), d) for a, b in zip(arrays['Points'][k], xi)))
    print('vtkCloud at %s: largest difference to the written T, position %.2g' % (time, worst))
    if not worst < 1e-6:
        failures.append('vtkCloud at %s: T or position differ by %.3g' % (time, worst))

for f in failures:
    print('FAIL: ' + f)
print('PASS' if not failures else 'FAIL')
sys.exit(1 if failures else 0)
