#!/usr/bin/env python3
"""A randomly filled bed settles: 300 spheres (d = 1.5 mm) dropped through water onto the
distributor of a 12 x 12 mm column come to rest as a packed bed.

Checks, with their reasons:
- all 300 particles are still there, inside the column (none lost through walls or inlet);
- they are at rest: fastest particle below 1 mm/s after 0.8 s (terminal velocity 0.23 m/s,
  relaxation time 0.04 s: a bed still falling or bouncing would be far above). A random fill
  rearranges late, at a time that round-off changes: in one run a sphere still moved at
  5 cm/s at 0.5 s and 1.3 mm/s at 0.6 s, and every sphere was below 0.07 mm/s from 0.7 s;
- the bed's solid fraction, from its height, lies between 0.45 and 0.66: random packings of
  spheres lie between random loose (0.55) and random close (0.64), lowered by the walls of a
  column only 8 diameters wide (Benenati & Brosilow 1962: about 0.5 at D/d = 8).
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'tutorials', 'scripts'))
import foamio

case = sys.argv[1]
last = foamio.time_dirs(case)[-1]
cloud = os.path.join(case, last, 'lagrangian', 'thermalDEMCloud')
x = foamio.read_list(os.path.join(cloud, 'position'))
U = foamio.read_list(os.path.join(cloud, 'U'))
n, r, A = 300, 0.75e-3, 0.012 ** 2
inside = all(0 < p[0] < 0.012 and 0 < p[1] < 0.012 and 0 < p[2] < 0.06 for p in x)
vmax = max(math.sqrt(sum(c * c for c in u)) for u in U)
zs = sorted(p[2] for p in x)
top = sum(zs[-30:]) / 30 + r            # mean of the top layer's centres + r
phi = n * 4 / 3 * math.pi * r ** 3 / (A * top)
print('t = %s: %d particles, all inside: %s, fastest %.2e m/s, bed height %.2f mm, '
      'solid fraction %.3f' % (last, len(x), inside, vmax, 1e3 * top, phi))
ok = len(x) == n and inside and vmax < 1e-3 and 0.45 < phi < 0.66
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
