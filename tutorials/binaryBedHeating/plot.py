#!/usr/bin/env python3
"""Segregation and heating of the binary bed: each kind's mean height and mean temperature
against time, and the fines in the column, from the written clouds, into
<case>/plots/segregation.png.
    python3 plot.py [case]"""
import os
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from species import injected, species  # noqa: E402

case = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
s = species(case)
fig, (a, b, c) = plt.subplots(1, 3, figsize=(14, 4))
style = {'small': ('tab:blue', 'small, 1.5 mm'), 'large': ('tab:red', 'large, 2.5-3 mm'),
         'fines': ('tab:green', 'fines, 0.35-0.45 mm')}
entered = injected(case)     # the kinds that enter during the run, and when
for k, v in s.items():
    colour, label = style.get(k, (None, k))
    a.plot(v['time'], [1000 * h for h in v['height']], color=colour, marker='.', label=label)
    b.plot(v['time'], [T - 273.15 for T in v['T']], color=colour, marker='.', label=label)
changing = [k for k, v in s.items() if v['n'] and min(v['n']) != max(v['n'])]
for k in changing:
    v = s[k]
    colour, label = style.get(k, (None, k))
    c.plot(v['time'], v['n'], color=colour, marker='o', label=label)
c.set_title('; '.join('%s: in from %g s' % (k, t) for k, t in sorted(entered.items(), key=lambda e: e[1]))
            or 'particles in the column')
c.legend(loc='best')
c.set_xlabel('time [s]')
c.set_ylabel('particles in the column')
c.set_ylim(bottom=0)
a.set_xlabel('time [s]')
a.set_ylabel('mean height [mm]')
a.set_ylim(bottom=0)
a.set_title('segregation: the large spheres sink')
a.legend(loc='best')
b.set_xlabel('time [s]')
b.set_ylabel('mean particle temperature [C]')
b.set_title('heating by the water entering at 80 C')
b.legend(loc='lower right')
fig.tight_layout()
os.makedirs(os.path.join(case, 'plots'), exist_ok=True)
out = os.path.join(case, 'plots', 'segregation.png')
fig.savefig(out, dpi=110)
print('wrote', out)
