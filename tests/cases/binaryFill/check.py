#!/usr/bin/env python3
"""The fill of two kinds with size distributions (run frozen for one step: the fill as placed).

- counts: 300 of kind 0 (small), 60 of kind 1 (large), ids 0..359, small first;
- no two spheres overlap, of the same kind or not (gap >= -1e-12 m, round-off of the centres),
  and every sphere lies inside the fill box (0..12 mm, 0..12 mm, 0..40 mm);
- the diameters follow their laws: every one within [min, max]; the sample mean within 4
  standard errors of the law's mean. small: normal mean 1.2 mm, sd 0.1 mm, truncated at
  +-2 sd, whose mean is 1.2 mm by symmetry and whose sd is
  0.1 mm sqrt(1 - 2*2 phi(2)/(Phi(2) - Phi(-2))) = 0.0880 mm (Johnson, Kotz & Balakrishnan
  1994). large: table 2-2.4-3 mm with F 0, 0.5, 1: mean 0.5*2.2 + 0.5*2.7 = 2.45 mm, sd from
  the two uniform halves. Four standard errors: a fixed seed gives a fixed sample, which a
  wrong law (say the other kind's, or the untruncated normal's 1 mm and up) misses by far more.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'tutorials', 'scripts'))
import foamio

case = sys.argv[1]
t = [d for d in foamio.time_dirs(case) if float(d) > 0][0]
c = os.path.join(case, t, 'lagrangian', 'thermalDEMCloud')
x = foamio.read_list(os.path.join(c, 'position'))
d = foamio.read_list(os.path.join(c, 'd'))
kind = [int(k) for k in foamio.read_list(os.path.join(c, 'kind'))]
ids = [int(i) for i in foamio.read_list(os.path.join(c, 'id'))]
ok = True


def fail(msg):
    global ok
    print('FAIL:', msg)
    ok = False


n = [kind.count(0), kind.count(1)]
print('kinds: %d small, %d large' % tuple(n))
if n != [300, 60]:
    fail('expected 300 small and 60 large')
if sorted(ids) != list(range(360)) or any((i < 300) != (k == 0) for i, k in zip(ids, kind)):
    fail('ids are not 0..299 for the small kind and 300..359 for the large one')
worst = 1.0
for i in range(len(x)):
    r = d[i] / 2
    for a, lo, hi in zip(x[i], (0, 0, 0), (0.012, 0.012, 0.04)):
        if a - r < lo - 1e-12 or a + r > hi + 1e-12:
            fail('sphere %d sticks out of the fill box' % ids[i])
    for j in range(i):
        gap = math.dist(x[i], x[j]) - (d[i] + d[j]) / 2
        worst = min(worst, gap)
print('smallest gap between two spheres %.3g m (bound -1e-12)' % worst)
if worst < -1e-12:
    fail('two spheres overlap')

phi = lambda z: math.exp(-z * z / 2) / math.sqrt(2 * math.pi)
Phi = lambda z: 0.5 * math.erfc(-z / math.sqrt(2))
laws = {0: ('small (normal)', 1.0e-3, 1.4e-3, 1.2e-3, 1e-4 * math.sqrt(1 - 4 * phi(2) / (Phi(2) - Phi(-2)))),
        1: ('large (table)', 2.0e-3, 3.0e-3, 2.45e-3,
            math.sqrt(0.5 * (2.2e-3**2 + 0.4e-3**2 / 12) + 0.5 * (2.7e-3**2 + 0.6e-3**2 / 12) - 2.45e-3**2))}
for k, (name, lo, hi, mean, sd) in laws.items():
    dk = [di for di, ki in zip(d, kind) if ki == k]
    m = sum(dk) / len(dk)
    se = sd / math.sqrt(len(dk))
    print('%s: d %.4g to %.4g m (law %.4g to %.4g), mean %.5g m, law %.5g +- %.2g (4 se)'
          % (name, min(dk), max(dk), lo, hi, m, mean, 4 * se))
    if min(dk) < lo or max(dk) > hi:
        fail('%s: a diameter outside [%g, %g]' % (name, lo, hi))
    if abs(m - mean) > 4 * se:
        fail('%s: mean diameter off its law by more than 4 standard errors' % name)
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
