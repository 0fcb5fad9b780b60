#!/usr/bin/env python3
"""Checks of a binaryBedHeating run (the full 4 s or the short 0.2 s of the test).

At every row of bed.dat:
- the energy balance closes: |relResidual| <= 1e-8 (the heat in through the inlet and
  outlet, minus what the escaped particles carried out, equals what the water and the
  particles stored; the discrete balance is exact up to round-off and the linear solvers'
  1e-12 tolerance, so 1e-8 leaves four orders of margin);
- the particle count closes: N_particles = 950 + N_injected - N_escaped (N_injected when the
  case injects).
Both bed kinds must have taken heat (their mean temperature above the initial 298.15 K by 1 K),
and the fines' batch (300) must have entered, and all of it must have left by the end: their
terminal velocity, 0.05-0.07 m/s (Brown & Lawler's drag), is below the 0.15 m/s of the
water above the bed.
At the end of a run of 3 s or more:
- both kinds within 0.5 K of the water's 353.15 K: the walls are adiabatic, so the only
  steady state is the inlet temperature (the bed's time constant, m c_p / (rho c U A) with
  Gunn's h per sphere, is under 0.2 s: 3 s is over 15 of them);
- the large spheres lie lower than the small ones, by at least 2 mm: in a liquid-fluidised
  bed of one density the spheres with the higher terminal velocity settle beneath the others
  (Richardson & Zaki 1954: a layer's porosity follows (U/U_t)^(1/n); the large spheres'
  U_t is about 1.5 times the small ones').
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from species import foamio, species  # noqa: E402

case = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
bed = foamio.read_bed(case)
ok = True


def fail(msg):
    global ok
    print('FAIL:', msg)
    ok = False


n0 = 950
worst = max(abs(r) for r in bed['relResidual'])
print('%d rows; largest relative energy residual %.3g (bound 1e-8)' % (len(bed['time']), worst))
if not worst <= 1e-8:
    fail('the energy balance does not close')
injected = bed.get('N_injected', [0] * len(bed['time']))
bad = [t for t, n, i, e in zip(bed['time'], bed['N_particles'], injected, bed['N_escaped'])
       if int(n) != n0 + int(i) - int(e)]
print('particles at the end: %d (%d injected, %d escaped)'
      % (bed['N_particles'][-1], injected[-1], bed['N_escaped'][-1]))
if bad:
    fail('N_particles != %d + N_injected - N_escaped at t = %s' % (n0, bad[:3]))

s = species(case)
tEnd = s['small']['time'][-1]
if int(injected[-1]) != 300:
    fail('expected the batch of 300 fines to enter, %d did' % injected[-1])
if s['fines']['n'][-1] != 0 or int(bed['N_escaped'][-1]) != 300:
    fail('the fines did not all leave (%d still in the column)' % s['fines']['n'][-1])
for k in ('small', 'large'):
    v = s[k]
    print('%-5s: %d spheres, mean height %.2f mm, mean T %.3f K at t = %g s'
          % (k, v['n'][-1], 1000 * v['height'][-1], v['T'][-1], tEnd))
    if not v['T'][-1] > 298.15 + 1:
        fail('%s spheres did not heat' % k)
    if tEnd >= 3 and abs(v['T'][-1] - 353.15) > 0.5:
        fail('%s spheres are not within 0.5 K of the water at the end' % k)
if tEnd >= 3 and not s['large']['height'][-1] < s['small']['height'][-1] - 0.002:
    fail('the large spheres do not lie at least 2 mm below the small ones')
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
