#!/usr/bin/env python3
"""Self-check of a heating run of this tutorial (Allrun.short runs it on the short variant,
Allrun on the full run). Exit status 1 if a check fails. Every bound and its reason:

  particles   the count in the last lagrangian output equals the 2244 of the settled bed:
              the DEM neither creates nor removes particles, a particle leaving the mesh
              stops the solver, so any other count is a lost particle. Exact.
  energy      bed.dat's residual of the heat balance (heat in through the inlet and outlet =
              change of fluid + particle heat), over the largest heat that has come in so far,
              stays below ENERGY_TOL at every coupling step. The scheme conserves heat by construction: the particles gain
              exactly what the fluid's implicit sink takes, and bed.dat's boundary fluxes use
              the same alphaPhi and T as the energy equation. What is left is round-off and
              the T solver's tolerance (1e-12): measured 1e-9 at the first step (small
              totals) and 2e-12 after 1.5 s; the bound 1e-8 keeps a factor 10 on the worst.
              Decomposed runs (processor* folders): the first step loses 4.8e-6 J (1.1e-6
              of its heat) at the processor patch, OpenFOAM's TVD limiter (limitedLinear)
              taking opposite values on the two sides of a face where T is still exactly
              uniform (its r uses sign(phiN - phiP), +1 for both +0 and -0); upwind closes
              to 1e-12 there. So in parallel the first step is bounded by FIRST_TOL_PAR and
              every later step's change of the residual by ENERGY_TOL of the heat in.
  monitor T   (the heat front reaches the outlet only after ~4 s, so the short run watches two
              planes, area averages in postProcessing/monitorLow|monitorHigh)
              y = 0.0315 m, near the distributor: the water there has passed only particles
              that heat up, and once the bed lifts off it is inlet water, so T rises towards
              100 C; asserted non-decreasing within MONO_TOL (bed mixing) and risen by
              RISE_MIN of the inlet-bed difference by the end.
              y = 0.2015 m: risen by RISE_MIN, but not monotonic: the lifted bed's cold
              particles pass through this plane (measured drops of 17 K at 1.1-1.3 s), so
              only its rise and bounds are asserted.
  outlet T    bounded by the inlet and initial temperatures within BOUND_TOL (the scheme is
              bounded: limitedLinear, the exchange is exact), non-decreasing within
              OUTLET_TOL = 15 K: the heat front reaches the outlet as plumes with pockets of
              cooler water between them (see the snapshot at 2 s), so the outlet's area
              average dips as they pass: by 0.1-0.2 of the 75 K step within 0.1-0.2 s in the
              speed-accuracy chart's 5 s runs (tutorials/speedAccuracy), 9.3 K at 3.8-4.0 s
              in the 30 s run of 12 Dec (the 3D-fluid case of the morning dipped 1.07 K);
              with 5 s or more of heating also risen by RISE_MIN (the water needs about
              0.75 m / 0.187 m/s = 4 s to cross the column, so a shorter run only sees the
              monitor plane rise).
  mid-plane   every centre within 1e-6 m of z = d/2: the frontAndBack DEM planes, which every
              particle touches, hold them there (measured: exactly d/2); without them a
              layer squeezed in its plane buckles out of it and this check fails first.
  particles T mean particle temperature non-decreasing while heating within TP_DROP_TOL =
              0.01 K, and every particle between 25 C and 100 C within TP_BOUND_TOL = 1e-3 K.
              The particles relax towards the water around them and cannot leave its range,
              but the water's conservative energy equation is bounded only to its continuity
              error: 1e-5 to 3e-5 K below 25 C in the cooling of a 30 s run (22 Dec, E 1e7,
              DEM step 8.6e-6 s), and particles 1e-5 K below it (1.3e-5 K in bed.dat's
              Tp_min). The bound is 33 x the water's largest undershoot.
              The mean particle temperature is not monotonic exactly either: once the
              particles are within 0.5 K of the inlet the expanding bed meets pockets of water
              cooler than itself (largest fall 0.0030 K, at ~5.7 s of the 30 s run of 12 Dec);
              with 25 C water let in by backflow at the outlet (the earlier inletOutlet outlet
              condition) it fell by 0.83 K, which this check caught.

    python3 check.py <case>
"""
import os
import sys

import lfb

N_PARTICLES = 2244
D = 0.0015              # particle diameter = slab thickness [m]
T_IN, T_0 = 373.15, 298.15
ENERGY_TOL = 1e-8
FIRST_TOL_PAR = 1e-5    # first coupling step of a decomposed run, see above
MONO_TOL = 0.5          # [K] near the distributor
OUTLET_TOL = 15.0       # [K] at the outlet, see above
BOUND_TOL = 0.05        # [K]
RISE_MIN = 0.5          # of T_IN - T_0
TP_DROP_TOL = 0.01      # [K], see above
TP_BOUND_TOL = 1e-3     # [K], see above

failed = []


def check(ok, what):
    print('  %s  %s' % ('PASS' if ok else 'FAIL', what))
    if not ok:
        failed.append(what)


def largest_drop(T):
    """Largest fall below the running maximum [K]."""
    top, drop = -1e30, 0.0
    for x in T:
        top = max(top, x)
        drop = max(drop, top - x)
    return drop


def rising(name, t, T, mono_tol):
    rise = (T[-1] - T_0) / (T_IN - T_0)
    print('%s: %d samples to t = %.3g s, T %.3f -> %.3f K (max %.3f K), rise %.3f of '
          'T_in - T_0, largest drop %.3g K' % (name, len(T), t[-1], T[0], T[-1], max(T), rise,
                                               largest_drop(T)))
    check(min(T) >= T_0 - BOUND_TOL and max(T) <= T_IN + BOUND_TOL,
          '%s T within [%.2f, %.2f] K +- %.2f K' % (name, T_0, T_IN, BOUND_TOL))
    if mono_tol is not None:
        check(largest_drop(T) <= mono_tol, '%s T non-decreasing within %.2f K'
              % (name, mono_tol))
    return rise


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else 'run'
    bed = lfb.read_bed(case)
    t_end = bed['time'][-1]
    heat = [k for k, x in enumerate(bed['time']) if x <= 15.0]
    print('check.py: %s, %d coupling steps to t = %g s' % (case, len(bed['time']), t_end))

    name, x, Tp = lfb.last_cloud(case)
    print('particles: %d at t = %s s (expected %d)' % (len(x), name, N_PARTICLES))
    check(len(x) == N_PARTICLES, 'no particle lost')
    dz = max(abs(p[2] - 0.5 * D) for p in x)
    print('particles: largest distance from the mid-plane z = d/2: %.3g m' % dz)
    check(dz < 1e-6, 'particles stay on the mid-plane within 1e-6 m (held by the frontAndBack '
          'planes)')

    # The residual against the largest heat that has come in so far (the current E_in falls
    # back towards 0 in the cooling period: the heat that came in goes out again, 0.68 J left
    # of 17540 J at 30 s); bed.dat's relResidual uses a running largest scale too
    res, Ein = bed['residual'], bed['E_in']
    scale, top = [], 0.0
    for e, q in zip(Ein, bed['E_particles']):
        top = max(top, abs(e), abs(q))
        scale.append(top if top > 0 else 1.0)
    rel = [r / sc for r, sc in zip(res, scale)]
    worst = max(abs(r) for r in rel)
    print('energy: residual last %.3g J, largest |residual| / (largest heat in so far) %.3g; '
          'E_particles %.4g J, E_in %.4g J (largest %.4g J)'
          % (res[-1], worst, bed['E_particles'][-1], Ein[-1], scale[-1]))
    if any(d.startswith('processor') for d in os.listdir(case)):
        later = max(abs(r - res[0]) / sc for r, sc in zip(res[1:], scale[1:]))
        print('energy (decomposed): first step %.3g J (%.3g of its heat), later steps change '
              'it by at most %.3g of the heat in' % (res[0], rel[0], later))
        check(abs(rel[0]) < FIRST_TOL_PAR, 'energy: first step |relResidual| < %g (decomposed)'
              % FIRST_TOL_PAR)
        check(later < ENERGY_TOL, 'energy balance closes to %g at every later step' % ENERGY_TOL)
    else:
        check(worst < ENERGY_TOL, 'energy balance |residual| < %g of the heat in, every step'
              % ENERGY_TOL)

    def monitor(*names):
        for name in names:
            try:
                t, T = lfb.surface_average(case, name)
            except OSError:
                continue
            return zip(*[(x, y) for x, y in zip(t, T) if x <= 15.0])
        return None

    low = monitor('monitorLow')
    check(low is not None or t_end >= 5.0,
          'monitorLow output present, or the run long enough (>= 5 s) to check the outlet')
    if low:
        t, T = low
        r = rising('monitor plane y = 0.0315 m', t, T, MONO_TOL)
        check(r >= RISE_MIN, 'monitor plane y = 0.0315 m: T risen by >= %.2f of T_in - T_0'
              % RISE_MIN)
    high = monitor('monitorHigh', 'monitorT')
    if high:
        t, T = high
        r = rising('monitor plane y = 0.2015 m', t, T, None)
        check(r >= RISE_MIN, 'monitor plane y = 0.2015 m: T risen by >= %.2f of T_in - T_0'
              % RISE_MIN)

    t, T = lfb.outlet_temperature(case)
    t, T = zip(*[(a, b) for a, b in zip(t, T) if a <= 15.0])
    r = rising('outlet', t, T, OUTLET_TOL)
    if t[-1] >= 5.0:
        check(r >= RISE_MIN, 'outlet T risen by >= %.2f of T_in - T_0' % RISE_MIN)

    Tm = [bed['Tp_mean'][k] for k in heat]
    print('particle T: mean %.3f -> %.3f K, min %.3f, max %.3f K at t = %g s'
          % (Tm[0], Tm[-1], bed['Tp_min'][heat[-1]], bed['Tp_max'][heat[-1]],
             bed['time'][heat[-1]]))
    check(largest_drop(Tm) <= TP_DROP_TOL, 'mean particle T non-decreasing while heating within '
          '%g K (largest fall %.3g K)' % (TP_DROP_TOL, largest_drop(Tm)))
    check(min(Tp) >= T_0 - TP_BOUND_TOL and max(Tp) <= T_IN + TP_BOUND_TOL,
          'particle temperatures within [%.2f, %.2f] K +- %g K (lowest %.6f, highest %.6f)'
          % (T_0, T_IN, TP_BOUND_TOL, min(Tp), max(Tp)))

    if failed:
        print('check.py: %d check(s) FAILED' % len(failed))
        sys.exit(1)
    print('check.py: all checks passed')


if __name__ == '__main__':
    main()
