#!/usr/bin/env python3
"""Energy balance of a short heating run: what enters through the boundaries (and from walls)
equals what the fluid and the particles store, row by row of bed.dat.

Hot water (80 C) flows at 1 cm/s through 294 aluminium spheres at 25 C that settle into
contact meanwhile. The discrete balance is exact (the particles receive the heat the fluid's
implicit sink took, the fluid's boundary fluxes are those of its own equation), so what is
left is round-off and the linear solvers' tolerance (1e-12): the bound is 1e-6 relative.
That the particles really heated is checked too (a balance of nothing would pass):
they must gain at least 1 % of the heat that entered.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'tutorials', 'scripts'))
import foamio

bed = foamio.read_bed(sys.argv[1])
worst = max(abs(r) for r in bed['relResidual'])
Ein, Ep = bed['E_in'][-1], bed['E_particles'][-1]
print('%d coupling steps; energy in %.4g J, particles gained %.4g J, fluid %.4g J'
      % (len(bed['time']), Ein, Ep, bed['E_fluid'][-1]))
print('largest relative energy residual %.3g (bound 1e-6)' % worst)
ok = True
if not worst < 1e-6:
    print('FAIL: energy balance does not close'); ok = False
if not (Ein > 0 and Ep > 0.01 * Ein):
    print('FAIL: the particles did not take heat (%.4g J of %.4g J)' % (Ep, Ein)); ok = False
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
