#!/usr/bin/env python3
"""Contact conduction in a case: two aluminium spheres (d = 1.5 mm, 25 C) stacked on a floor
held at 125 C, in still water (no energy equation: conduction only). Heat flows floor -> lower
sphere -> upper sphere through Hertz contacts, H = 2 lambda a (seed eq. 10), with the contact
radius a = (3 F R*/(4 E*))^(1/3) set by the load: the upper sphere's weight less buoyancy on the
sphere-sphere contact, both spheres' on the floor contact (rigid floor). The two temperatures
then follow the linear system
    C dT1/dt = Hw (Tw - T1) + H (T2 - T1),   C dT2/dt = H (T1 - T2),   C = m c_p,
solved here exactly (2 x 2 eigen-decomposition). Same law as the library's conduction tests,
now through the solver, its walls from the mesh and its particle set-up.
Tolerance: 0.01 K of the 100 K span (1e-4). Reason: the spheres start at their static overlaps,
so the contacts carry the static loads from the first step; what is left is the DEM's small
oscillation about them (1e-4 of the overlap at most) and rounding. (Started 0.01 mm apart, the
bouncing before they settle costs 0.7 K at 0.5 s: the test sees the contact history.)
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
E, nu, rho_p, cp, lam, R = 6.9e7, 0.35, 2700.0, 900.0, 237.0, 0.75e-3
rho_f, g = 1000.0, 9.81
m = rho_p * 4 / 3 * math.pi * R ** 3
W = m * g * (1 - rho_f / rho_p)                     # weight less buoyancy [N]
C = m * cp


def radius(F, Rstar, Estar):
    return (3 * F * Rstar / (4 * Estar)) ** (1 / 3)


H = 2 * lam * radius(W, R / 2, E / (2 * (1 - nu ** 2)))
Hw = 2 * lam * radius(2 * W, R, E / (1 - nu ** 2))
Tw, T0 = 398.15, 298.15
# u = T - Tw: du/dt = A u, A = [[-(Hw + H), H], [H, -H]] / C
a11, a12, a22 = -(Hw + H) / C, H / C, -H / C
tr, det = a11 + a22, a11 * a22 - a12 * a12
l1 = tr / 2 + math.sqrt(tr * tr / 4 - det)
l2 = tr / 2 - math.sqrt(tr * tr / 4 - det)


def exact(t):
    # eigenvectors (a12, l - a11); u0 = (T0 - Tw) (1, 1)
    v1, v2 = (a12, l1 - a11), (a12, l2 - a11)
    u0 = T0 - Tw
    det_v = v1[0] * v2[1] - v2[0] * v1[1]
    c1 = (u0 * v2[1] - v2[0] * u0) / det_v
    c2 = (v1[0] * u0 - u0 * v1[1]) / det_v
    e1, e2 = math.exp(l1 * t), math.exp(l2 * t)
    return (Tw + c1 * v1[0] * e1 + c2 * v2[0] * e2, Tw + c1 * v1[1] * e1 + c2 * v2[1] * e2)


print('H = %.4e W/K (a = %.3f um), Hw = %.4e W/K; time constants %.3f s, %.3f s'
      % (H, 1e6 * H / (2 * lam), Hw, -1 / l1, -1 / l2))
worst = 0.0
for t in foamio.time_dirs(case)[1:]:
    pos = foamio.read_list(os.path.join(case, t, 'lagrangian', 'thermalDEMCloud', 'position'))
    T = foamio.read_list(os.path.join(case, t, 'lagrangian', 'thermalDEMCloud', 'T'))
    lower, upper = (T[0], T[1]) if pos[0][2] < pos[1][2] else (T[1], T[0])
    e1, e2 = exact(float(t))
    worst = max(worst, abs(lower - e1), abs(upper - e2))
    print('t = %s s: lower %.3f K (exact %.3f), upper %.3f K (exact %.3f)' % (t, lower, e1, upper, e2))
print('largest difference %.2e K (bound 0.01 K)' % worst)
ok = worst < 0.01

# The run's mechanism budget (end of the log): all heat the upper sphere gained came through
# the sphere-sphere contact, so the particle-particle conduction it reports must equal
# C (T_upper - T0) at the end, to the 1e-3 its printed digits and the bound above allow.
log = open(sys.argv[2] if len(sys.argv) > 2 else os.path.join(case, 'log.thermalDEMFoam')).read()
line = [l for l in log.splitlines() if l.strip().startswith('particle-particle conduction')][-1]
budget = float(line.split()[2])
gained = C * (upper - T0)
print('budget: particle-particle conduction %.5g J, upper sphere gained %.5g J' % (budget, gained))
ok = ok and abs(budget / gained - 1) < 1e-3
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
