#!/usr/bin/env python3
"""Two kinds of particle settle side by side in hot water: each follows its own size and material.

An aluminium sphere (d 1.5 mm, 2700 kg/m3, c_p 900) and a glass one (d 1 mm, 2500 kg/m3,
c_p 840), 298.15 K, in water at 353.15 K, in two columns of cells. Each kind must reach its
own terminal velocity and heat with its own time constant:

- terminal velocity: the balance of buoyant weight and Brown & Lawler's (2003) drag,
  (rho_p - rho_f) V g = C_D/8 pi rho_f d^2 U^2, solved for U. For the aluminium sphere this is
  the reference data's 0.2272 m/s (section 3), for the glass one 0.1475 m/s. Tolerance 1 %, as
  in settlingParticle (the cell's fluid fraction and the drag's one-step lag).
- heating: the lumped particle (Biot number h d / (6 lambda) below 0.1 for aluminium; glass 1.0
  W/(m K) gives 0.9, but the model, as the seed paper's, is lumped) relaxes to the fluid as
  exp(-t/tau), tau = m c_p / (h pi d^2), h = Nu lambda_f / d with Gunn's (1978) Nusselt number
  at eps = 1 and the terminal Re (reference data, section 4). Measured between two written
  times after both spheres fall steadily. Tolerance 2 %: the fluid the spheres pass is cooled
  by them by at most 0.01 K, and Re still relaxes in the first of the two windows.
Giving the glass sphere the aluminium kind's material made it miss by +8 % and +12 %.
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'tutorials', 'scripts'))
import foamio

case = sys.argv[1]
rho_f, nu_f, cp_f, lambda_f, g, T_f = 1000.0, 1e-6, 4200.0, 0.6, 9.81, 353.15
kinds = {0: ('aluminium', 1.5e-3, 2700.0, 900.0, ('0.15', '0.25')),
         1: ('glass', 1.0e-3, 2500.0, 840.0, ('0.1', '0.2'))}


def cd_re(Re):      # Brown & Lawler (2003): C_D Re
    return 24 * (1 + 0.150 * Re**0.681) + 0.407 * Re**2 / (Re + 8710)


def terminal(d, rho_p):
    lo, hi = 1e-6, 5.0        # bisection of weight - drag, which falls with U
    f = lambda U: (rho_p - rho_f) * math.pi / 6 * d**3 * g - cd_re(U * d / nu_f) / (U * d / nu_f) * math.pi / 8 * rho_f * d * d * U * U
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def read(t):
    c = os.path.join(case, t, 'lagrangian', 'thermalDEMCloud')
    return (foamio.read_positions(os.path.join(c, 'positions')), foamio.read_list(os.path.join(c, 'T')),
            [int(k) for k in foamio.read_list(os.path.join(c, 'kind'))], foamio.read_list(os.path.join(c, 'd')))


failed = False
Pr = nu_f * rho_f * cp_f / lambda_f
state = {t: read(t) for t in ('0.1', '0.15', '0.2', '0.25', '0.3')}
for k, (name, d, rho_p, cp_p, (t0, t1)) in kinds.items():
    def of(t):
        pos, T, kind, dd = state[t]
        i = kind.index(k)
        assert abs(dd[i] - d) < 1e-12, '%s: d %g, expected %g' % (name, dd[i], d)
        return pos[i][2], T[i]
    U_ref = terminal(d, rho_p)
    U = (of('0.2')[0] - of('0.3')[0]) / 0.1
    Re = U_ref * d / nu_f
    Nu = 2 * (1 + 0.7 * Re**0.2 * Pr**(1 / 3)) + 0.13 * Re**0.7 * Pr**(1 / 3)     # Gunn, eps = 1
    tau_ref = rho_p * math.pi / 6 * d**3 * cp_p / (Nu * lambda_f / d * math.pi * d * d)
    tau = (float(t1) - float(t0)) / math.log((T_f - of(t0)[1]) / (T_f - of(t1)[1]))
    eU, eT = U / U_ref - 1, tau / tau_ref - 1
    print('%-9s terminal velocity %.5f m/s, expected %.5f: %+.2f %% (bound 1 %%); heating time '
          'constant %.5f s, expected %.5f (Re %.1f, Nu %.2f): %+.2f %% (bound 2 %%)'
          % (name, U, U_ref, 100 * eU, tau, tau_ref, Re, Nu, 100 * eT))
    if abs(eU) > 0.01 or abs(eT) > 0.02:
        failed = True
if failed:
    print('FAIL')
    sys.exit(1)
print('PASS')
