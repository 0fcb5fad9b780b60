#!/usr/bin/env python3
"""One aluminium sphere (d = 1.5 mm, 25 C) held in water at 80 C flowing at 5 cm/s: its
temperature against the lumped solution T(t) = T_f + (T_0 - T_f) exp(-t/tau),
tau = rho_p c_p d / (6 h), with h = Nu lambda_f / d from Gunn's correlation evaluated here,
independently of the solver, at Re = eps d U/(eps nu) and the cell's fluid fraction.

Biot = h d/(6 lambda_p) is 6e-3: the lumped model holds. Tolerance on the normalised
temperature (T - T_f)/(T_0 - T_f): 2e-3 absolute. Reason: the particle cools the water of its
cell by G (T_f - T_p)/(rho c U A), at most 4.5e-4 of the temperature difference, and the
solver's update is the exact exponential per step, so the rest is rounding.
The solver's h must match this Gunn h within 2e-3: the particle's cell holds 7.4e-4 of solid,
and the velocity it sees in that cell lies between U and U/eps (a discretisation matter),
which moves Re by up to 7.4e-4 and h by about half of it.
"""
import math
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
    import foamio
except ImportError:
    sys.exit('check.py: no foamio.py; in a copied case, source <thermalDEMFoam>/etc/bashrc first')

case = sys.argv[1] if len(sys.argv) > 1 else here
bed = foamio.read_bed(case)
d, rho_p, cp_p = 1.5e-3, 2700.0, 900.0
rho, nu, cp, lam = 1000.0, 1e-6, 4200.0, 0.6
U = 0.05
Vcell = 0.02 * 0.02 * 0.006
eps = 1 - math.pi / 6 * d ** 3 / Vcell
Re = eps * d * (U / eps) / nu
Pr = rho * nu * cp / lam
c = Pr ** (1.0 / 3)
Nu = (7 - 10 * eps + 5 * eps ** 2) * (1 + 0.7 * Re ** 0.2 * c) + (1.33 - 2.4 * eps + 1.2 * eps ** 2) * Re ** 0.7 * c
h = Nu * lam / d
tau = rho_p * cp_p * d / (6 * h)
Tf, T0 = 353.15, 298.15
worst = 0.0
for t, Tp in zip(bed['time'], bed['Tp_mean']):
    exact = math.exp(-t / tau)
    worst = max(worst, abs((Tp - Tf) / (T0 - Tf) - exact))
print('Re %.2f, Pr %.2f, Gunn Nu %.3f, h %.1f W/m2K (solver mean h %.1f), tau %.4f s'
      % (Re, Pr, Nu, h, bed['h_mean'][-1], tau))
print('T_p after %.2f s: %.4f K, lumped %.4f K; largest normalised difference %.2e (bound 2e-3)'
      % (bed['time'][-1], bed['Tp_mean'][-1], Tf + (T0 - Tf) * math.exp(-bed['time'][-1] / tau), worst))
ok = worst < 2e-3 and abs(bed['h_mean'][-1] / h - 1) < 2e-3
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
