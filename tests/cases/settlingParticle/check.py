#!/usr/bin/env python3
"""Terminal velocity of one aluminium sphere (d = 1.5 mm, 2700 kg/m3) settling in water.

Expected 0.2272 m/s: Brown-Lawler drag with buoyancy (reference data, section 3). The
particle's velocity is measured from its positions between two write times after it has
reached steady fall (relaxation time m/beta about 0.04 s; we start at 0.3 s, 8 of them).
Tolerance 1 %: the cell's fluid fraction 0.9996 changes the drag by eps^(2-4.75),
0.1 %, and the coupling's one-step lag of the drag is of order deltaT/(m/beta) = 1 %
of the acceleration, not of the speed, once the fall is steady.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'tutorials', 'scripts'))
import foamio

case = sys.argv[1]
t0, t1 = '0.3', '0.6'
z = {}
for t in (t0, t1):
    pos = foamio.read_positions(os.path.join(case, t, 'lagrangian', 'thermalDEMCloud', 'positions'))
    assert len(pos) == 1, 'expected one particle at t = %s, found %d' % (t, len(pos))
    z[t] = pos[0][2]
v = (z[t0] - z[t1]) / (float(t1) - float(t0))
expected = 0.2272
err = v / expected - 1
print('settling velocity %.5f m/s, expected %.4f m/s: %+.2f %%' % (v, expected, 100 * err))
if abs(err) > 0.01:
    print('FAIL: more than 1 % from the terminal velocity')
    sys.exit(1)
print('PASS')
