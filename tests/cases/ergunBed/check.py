#!/usr/bin/env python3
"""Pressure drop of a fixed bed of frozen spheres against Ergun (1952).

Set-up: simple-cubic lattice of d = 1.5 mm spheres (fluid fraction 1 - pi/6 = 0.4764 in every
bed cell), water, superficial velocity U = 5 mm/s upward, Gidaspow's drag (Ergun below
eps = 0.8). The measured gradient is between the centres of bed cells 2 and 4 (z = 9 and 21 mm),
away from the bed's ends. Tolerance 5 %. Steady plug flow: the solver's one-step lag
of the explicit drag vanishes at steady state, so agreement should be far better; a failure
means the momentum coupling (drag deposit, eps grad p) is wrong.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'tutorials', 'scripts'))
import foamio

case = sys.argv[1]
last = foamio.time_dirs(case)[-1]
p = foamio.read_internal_field(os.path.join(case, last, 'p'))
alpha = foamio.read_internal_field(os.path.join(case, last, 'alpha'))
rho, mu, d, U = 1000.0, 1e-3, 1.5e-3, 0.005
eps = 1 - math.pi / 6
layer = lambda k: sum(p[4 * k:4 * k + 4]) / 4      # 2 x 2 cells a layer
a_bed = sum(alpha[4:16]) / 12
dpdz = -rho * (layer(3) - layer(1)) / 0.012          # [Pa/m]
ergun = (150 * (1 - eps) ** 2 * mu * U / (eps ** 3 * d ** 2)
         + 1.75 * (1 - eps) * rho * U ** 2 / (eps ** 3 * d))
err = dpdz / ergun - 1
print('bed fluid fraction %.5f (lattice %.5f)' % (a_bed, eps))
print('pressure gradient %.2f Pa/m, Ergun %.2f Pa/m: %+.3f %%' % (dpdz, ergun, 100 * err))
if abs(a_bed - eps) > 1e-9:
    print('FAIL: bed cells do not hold the lattice fluid fraction')
    sys.exit(1)
if abs(err) > 0.05:
    print('FAIL: more than 5 % from Ergun')
    sys.exit(1)
print('PASS')
