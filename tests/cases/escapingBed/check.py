#!/usr/bin/env python3
"""escapingBed: particles carried out through an open outlet (escapePatches).

Checks on bed.dat (a row per step):
- count: N_particles + N_escaped = 294 at every row (a particle is removed only once and none
  is lost elsewhere); more than half have left by the end (the test is not vacuous);
- momentum: carried up (below), Pz_escaped / M_escaped within the fluid's speeds;
- mass: M_escaped = N_escaped x (rho pi d^3/6) to 1e-9 relative (every particle is
  1.5 mm aluminium, 2700 kg/m3; bed.dat has 10 significant digits);
- energy: the balance (heat in through the boundaries = change of fluid and particle energy +
  m c T carried out) closes to 1e-8 of the largest energy moved at every row, while the heat
  carried out is more than a tenth of it (so the closure depends on counting it).
  In parallel (check.py <case> parallel) the balance is taken from the first row on: a
  decomposed run has an energy residual in its first step (here 1.9e-3 J, 1.4e-4 of that
  step's heat in) that does not depend on escapePatches; later steps must close to 1e-8.
    check.py <case> [parallel]
"""
import math, os, sys
import foamio

case = sys.argv[1]
bed = foamio.read_bed(case)
N0, d, rho = 294, 0.0015, 2700.0
m = rho * math.pi * d ** 3 / 6
ok = True
def fail(msg):
    global ok
    print('FAIL: ' + msg); ok = False

rows = len(bed['time'])
# momentum carried out: the particles are carried up through the outlet, so Pz_escaped > 0 and
# the mean exit speed Pz/M lies below the interstitial speed at the inlet's 0.4 m/s and the
# bed's densest fluid fraction (0.4/0.35 = 1.14 m/s); the column is symmetric about its axis,
# so |Px|, |Py| < 5 % of Pz. (Measured: 0.242 m/s; Px, Py 0.6 % of Pz.)
M, P = bed['M_escaped'][-1], [bed[c][-1] for c in ('Px_escaped', 'Py_escaped', 'Pz_escaped')]
print('carried out: P (%.4g %.4g %.4g) kg m/s, mean exit speed %.4g m/s'
      % (P[0], P[1], P[2], P[2] / M if M > 0 else float('nan')))
if not (M > 0 and 0 < P[2] / M < 0.4 / 0.35 and max(abs(P[0]), abs(P[1])) < 0.05 * P[2]):
    fail('the momentum carried out is not up the column, or faster than the fluid')
bad = [k for k in range(rows) if bed['N_particles'][k] + bed['N_escaped'][k] != N0]
if bad:
    k = bad[0]
    fail('t = %g: %d particles + %d escaped != %d' % (bed['time'][k], bed['N_particles'][k], bed['N_escaped'][k], N0))
n_out = bed['N_escaped'][-1]
print('escapingBed: %d rows to t = %g s; %d of %d particles left through the outlet, the first at t = %g s'
      % (rows, bed['time'][-1], n_out, N0, next((t for t, n in zip(bed['time'], bed['N_escaped']) if n > 0), float('nan'))))
if not n_out > N0 / 2: fail('only %d particles left: the test is nearly vacuous' % n_out)
dm = max(abs(M - n * m) / (n * m) for M, n in zip(bed['M_escaped'], bed['N_escaped']) if n > 0)
print('mass carried out vs N_escaped x m: %.3g relative' % dm)
if not dm <= 1e-9: fail('mass carried out differs from N_escaped particles\' mass')
parallel = len(sys.argv) > 2 and sys.argv[2] == 'parallel'
r0 = bed['residual'][0] if parallel else 0.0
if parallel:
    print('first step residual %.3g J (taken as the reference in parallel)' % r0)
scale = 0.0
worst = 0.0
for k in range(rows):
    scale = max(scale, abs(bed['E_fluid'][k]) + abs(bed['E_particles'][k]), abs(bed['E_in'][k]) + bed['E_escaped'][k])
    if scale > 0: worst = max(worst, abs(bed['residual'][k] - r0) / scale)
share = bed['E_escaped'][-1] / scale
print('energy: largest |residual| / largest energy moved %.3g; heat carried out %.6g J = %.3g of it'
      % (worst, bed['E_escaped'][-1], share))
if not worst <= 1e-8: fail('energy balance residual above 1e-8')
if not share > 0.1: fail('the heat carried out is too small for the check to depend on it')
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
