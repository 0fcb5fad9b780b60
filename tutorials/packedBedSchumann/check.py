#!/usr/bin/env python3
"""A packed bed heated by a hot-water front against Schumann's (1929) analytic solution.

Bed: 6400 held aluminium spheres (d = 1.5 mm) on a simple-cubic lattice, fluid fraction
eps = 1 - pi/6, 25 C; water at 80 C enters at U = 1 cm/s (superficial). Schumann's model is
what the solver solves here: plug flow, convection between fluid and particles with one h,
no conduction along the bed in either phase (the particles are held and do not touch the
fluid's neighbours; water's own conduction spreads the front by sqrt(2 kappa t/(rho c)) =
1.5 mm in 8 s, one cell). With xi = h a z/(rho c U), eta = h a (t - eps z/U)/((1-eps) rho_s c_s),
a = 6 (1-eps)/d, h from Gunn (computed here):
    theta_f = 1 - int_0^xi exp(-(s + eta)) I0(2 sqrt(s eta)) ds
    theta_s = theta_f - exp(-(xi + eta)) I0(2 sqrt(xi eta))
(Klinkenberg 1948's form; the integral by scipy's quad, I0 by scipy's i0e; the script checks
that it satisfies the two equations).
Tolerance: 0.06 on the normalised temperatures, largest difference over the bed at 4 s and
8 s. Reason: the TVD convection scheme (limitedLinear) smears a front over two to three
1.5 mm cells, and the front's own width is about 10 mm; the coupling step dt = 2 ms is
dt/tau_p = 0.02 of the particles' time constant, an error of 1 % in the exchange.
"""
import math
import os
import sys

import numpy as np
from scipy.integrate import quad
from scipy.special import i0e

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


def kernel(s, eta):
    """exp(-(s + eta)) I0(2 sqrt(s eta)), as exp(-(sqrt s - sqrt eta)^2) i0e(2 sqrt(s eta))
    (scipy's exponentially scaled I0) so that it does not overflow."""
    return np.exp(-(np.sqrt(s) - np.sqrt(eta)) ** 2) * i0e(2 * np.sqrt(s * eta))


def theta_f(xi, eta):
    if eta <= 0:
        return 0.0 if xi > 0 else 1.0
    return 1 - quad(kernel, 0, xi, args=(eta,), epsabs=1e-13, epsrel=1e-12, limit=200)[0]


def theta_s(xi, eta):
    if eta <= 0:
        return 0.0
    return theta_f(xi, eta) - kernel(xi, eta)


# the two equations: d theta_f/d xi = theta_s - theta_f, d theta_s/d eta = theta_f - theta_s
x0, e0, dl = 3.0, 4.0, 1e-4
r1 = (theta_f(x0 + dl, e0) - theta_f(x0 - dl, e0)) / (2 * dl) - (theta_s(x0, e0) - theta_f(x0, e0))
r2 = (theta_s(x0, e0 + dl) - theta_s(x0, e0 - dl)) / (2 * dl) - (theta_f(x0, e0) - theta_s(x0, e0))
assert abs(r1) < 1e-5 and abs(r2) < 1e-5, 'analytic solution does not satisfy its equations'

case = sys.argv[1] if len(sys.argv) > 1 else here
d, rho_s, c_s = 1.5e-3, 2700.0, 900.0
rho, nu, cp, lam = 1000.0, 1e-6, 4200.0, 0.6
U, eps = 0.01, 1 - math.pi / 6
Re, Pr = d * U / nu, rho * nu * cp / lam
c = Pr ** (1.0 / 3)
Nu = (7 - 10 * eps + 5 * eps ** 2) * (1 + 0.7 * Re ** 0.2 * c) + (1.33 - 2.4 * eps + 1.2 * eps ** 2) * Re ** 0.7 * c
h = Nu * lam / d
a = 6 * (1 - eps) / d
T0, Tin = 298.15, 353.15
dz, layers = 1.5e-3, 100
print('Gunn: Re %.1f, Nu %.2f, h %.0f W/m2K; h a %.3g W/m3K; front speed %.2f mm/s'
      % (Re, Nu, h, h * a, 1e3 * rho * cp * U / ((1 - eps) * rho_s * c_s + eps * rho * cp)))
ok = True
for t in ('4', '8'):
    T = foamio.read_internal_field(os.path.join(case, t, 'T'))
    Tp = foamio.read_list(os.path.join(case, t, 'lagrangian', 'thermalDEMCloud', 'T'))
    ids = foamio.read_list(os.path.join(case, t, 'lagrangian', 'thermalDEMCloud', 'id'))
    # 64 particles per layer, numbered layer by layer from the inlet
    layer_T = np.bincount(np.asarray(ids, dtype=int) // 64, weights=Tp, minlength=layers) / 64
    ef = es = 0.0
    for k in range(layers):
        z = (k + 0.5) * dz
        xi = h * a * z / (rho * cp * U)
        eta = h * a * (float(t) - eps * z / U) / ((1 - eps) * rho_s * c_s)
        ef = max(ef, abs((T[k] - T0) / (Tin - T0) - theta_f(xi, eta)))
        es = max(es, abs((layer_T[k] - T0) / (Tin - T0) - theta_s(xi, eta)))
    print('t = %s s: largest difference from Schumann, fluid %.3f, particles %.3f (bound 0.06)'
          % (t, ef, es))
    ok = ok and ef < 0.06 and es < 0.06
    # Continuity in a column of constant cross-section with held particles: alpha U = U_in in
    # every cell layer, bed, edges and free fluid alike (the face fluxes carry it to the
    # pressure solver's tolerance). Bound 5 %: a cell velocity from the cell-averaged pressure
    # gradient is 36 to 107 % off in the layers at the bed's edges; drag, Re and h of those
    # layers' particles are computed from it, and 5 % of U is the largest error in them that
    # keeps h (~U^0.7, Gunn) within the 0.06 of the temperatures above.
    Uz = np.asarray(foamio.read_internal_field(os.path.join(case, t, 'U')))[:, 2]
    alpha = np.asarray(foamio.read_internal_field(os.path.join(case, t, 'alpha')))
    err = alpha * Uz / U - 1
    k = int(np.argmax(np.abs(err)))
    print('t = %s s: largest |alpha U/U_in - 1| over the cell layers %.2g, layer %d (bound 0.05)'
          % (t, abs(err[k]), k))
    ok = ok and abs(err[k]) < 0.05
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
