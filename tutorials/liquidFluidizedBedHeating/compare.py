#!/usr/bin/env python3
"""A decomposed run of this tutorial against the serial run of the same span: the outlet
temperature curve within 1 % of the serial one. Exit status 1 if a check fails.

    python3 compare.py <serialCase> <parallelCase>

  curves      as theta = (T - T_0)/(T_in - T_0) on the serial run's output times, RMS
              difference (largest printed):
              - the outlet and the monitor plane y = 0.0315 m, near the distributor:
                below CURVE_TOL = 0.01 (the issue's 1 %). In the short variant the outlet
                has not risen yet (the heat needs ~3 s to get there); the monitor plane sees
                inlet water once the bed has lifted off (measured 0.0007).
              - the mean particle temperature: below TP_TOL = 0.03. The bed is chaotic: two
                serial runs whose DEM steps differ by 0.5 % (tutorials/speedAccuracy,
                flagship and flagship_N201, 12 Dec) differ by 0.0102 RMS (0.024 at most) over
                the same 1.5 s, so 1 % is the noise itself; 3 x that noise floor. Measured
                serial against 2 ranks: 0.0038 and 0.0164 (two builds).
              The plane y = 0.2015 m is printed, not asserted: the lifted bed's cold
              particles pass through it as clusters whose arrival is chaotic (serial and
              2 ranks 0.094 and 0.153 apart in RMS).
              Not to round-off: besides the chaos, the fluid's linear solvers stop at their
              tolerance (1e-8 for p), which differs between 1 and 2 ranks.
  count       both runs end with the 2244 particles (exact).
Each run's own checks (energy balance, bounds) are check.py's.
"""
import math
import sys

import lfb

T_IN, T_0 = 373.15, 298.15
CURVE_TOL = 0.01
TP_TOL = 0.03
N_PARTICLES = 2244

failed = []


def check(ok, what):
    print('  %s  %s' % ('PASS' if ok else 'FAIL', what))
    if not ok:
        failed.append(what)


def theta(T):
    return [(x - T_0) / (T_IN - T_0) for x in T]


def on_times(t, v, times):
    """v(t) at the given times (the nearest sample within half a step; both runs write at the
    same steps, so this is a lookup)."""
    out, k = [], 0
    for x in times:
        while k + 1 < len(t) and abs(t[k + 1] - x) <= abs(t[k] - x):
            k += 1
        out.append(v[k])
    return out


def compare(name, ts, vs, tp, vp, tol=CURVE_TOL):
    a = theta(vs)
    b = theta(on_times(tp, vp, ts))
    d = [abs(x - y) for x, y in zip(a, b)]
    rms = math.sqrt(sum(x * x for x in d) / len(d))
    print('%s: %d samples to t = %.3g s, theta serial %.4f -> %.4f, parallel -> %.4f; '
          'difference RMS %.3g, largest %.3g' % (name, len(d), ts[-1], a[0], a[-1], b[-1],
                                                 rms, max(d)))
    if tol is not None:
        check(rms <= tol, '%s: RMS difference from serial <= %g of T_in - T_0' % (name, tol))


def main():
    serial, parallel = sys.argv[1], sys.argv[2]
    for case in (serial, parallel):
        name, x, _ = lfb.last_cloud(case)
        print('%s: %d particles at t = %s s' % (case, len(x), name))
        check(len(x) == N_PARTICLES, '%s: all %d particles' % (case, N_PARTICLES))
    for name in ('outletT', 'monitorLow', 'monitorHigh'):
        ts, vs = lfb.surface_average(serial, name)
        tp, vp = lfb.surface_average(parallel, name)
        compare(name, ts, vs, tp, vp, None if name == 'monitorHigh' else CURVE_TOL)
    bs, bp = lfb.read_bed(serial), lfb.read_bed(parallel)
    compare('mean particle T', bs['time'], bs['Tp_mean'], bp['time'], bp['Tp_mean'], TP_TOL)
    print('compare.py: %s' % ('all checks passed' if not failed else
                              '%d FAILED: %s' % (len(failed), '; '.join(failed))))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
