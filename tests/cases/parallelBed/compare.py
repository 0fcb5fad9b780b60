#!/usr/bin/env python3
"""Compare a decomposed run (reconstructed) with the serial run of the same case, particle by
particle (matched by id) at the last time both wrote.

    compare.py <serialCase> <parallelCase> [--pos TOL] [--T TOL] [--Tmean TOL] [--heat TOL]

Prints the measured differences; exits 1 when one exceeds its tolerance:
  count      the particle count and the set of ids must be identical (exact);
  --pos      max |x_par - x_ser| / d over particles (d: the particle's diameter);
  --T        max |T_par - T_ser| / (T_ser - T_start) over particles, relative to the heating;
  --Tmean    max over bed.dat rows of |Tp_mean_par - Tp_mean_ser| / (Tp_mean_ser - Tp_mean_0);
  --heat     max over bed.dat rows of |residual| / max(|E_particles|, |E_in + wall|) in the
             parallel run (heat conservation: what the particles stored is what came in).
  --history  the contact histories at the last time (<time>/lagrangian/<cloud>/contact*,
             the parallel ones gathered by reconstructPar): the same contacts
             (gid, kind, other, triangle), and max |state_par - state_ser| over the largest
             |state| of each column below TOL.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'tutorials', 'scripts'))
import foamio

ap = argparse.ArgumentParser()
ap.add_argument('serial')
ap.add_argument('parallel')
ap.add_argument('--pos', type=float)
ap.add_argument('--T', type=float)
ap.add_argument('--Tmean', type=float)
ap.add_argument('--heat', type=float)
ap.add_argument('--history', type=float)
ap.add_argument('--T0', type=float, default=298.15)
a = ap.parse_args()


def cloud(case):
    last = foamio.time_dirs(case)[-1]
    d = os.path.join(case, last, 'lagrangian', 'thermalDEMCloud')
    ids = [int(round(float(v))) for v in foamio.read_list(os.path.join(d, 'id'))]
    x = foamio.read_list(os.path.join(d, 'position'))
    T = foamio.read_list(os.path.join(d, 'T'))
    dd = foamio.read_list(os.path.join(d, 'd'))
    return last, {i: (x[k], T[k], dd[k]) for k, i in enumerate(ids)}, len(ids)


ok = True
ts, S, ns = cloud(a.serial)
tp, Pp, npar = cloud(a.parallel)
print('serial t = %s: %d particles; parallel t = %s: %d particles (%d distinct ids)'
      % (ts, ns, tp, npar, len(Pp)))
if ts != tp or ns != npar or set(S) != set(Pp):
    print('FAIL: particle count or ids differ'); ok = False
else:
    dx = max(math.dist(S[i][0], Pp[i][0]) / S[i][2] for i in S)
    dT = max(abs(S[i][1] - Pp[i][1]) / max(abs(S[i][1] - a.T0), 1e-300) for i in S)
    heat = max(abs(S[i][1] - a.T0) for i in S)
    print('positions: max |dx|/d = %.3g; temperatures: max |dT|/(T - T0) = %.3g '
          '(largest heating %.4g K)' % (dx, dT, heat))
    if a.pos is not None and not dx <= a.pos:
        print('FAIL: positions differ by more than %g d' % a.pos); ok = False
    if a.T is not None and not dT <= a.T:
        print('FAIL: temperatures differ by more than %g of the heating' % a.T); ok = False

start = sorted(os.listdir(os.path.join(a.serial, 'postProcessing', 'thermalDEM')), key=float)[-1]
bs, bp = foamio.read_bed(a.serial, start), foamio.read_bed(a.parallel, start)
if len(bs['time']) != len(bp['time']):
    print('FAIL: bed.dat rows %d serial, %d parallel' % (len(bs['time']), len(bp['time'])))
    ok = False
else:
    T0s = bs['Tp_mean'][0] if 'Tp_mean' in bs else None
    d = [abs(p - s) / max(abs(s - a.T0), 1e-300) for s, p in zip(bs['Tp_mean'], bp['Tp_mean'])]
    print('particle-mean temperature: %d rows, max |dTmean|/(Tmean - T0) = %.3g'
          % (len(d), max(d)))
    if a.Tmean is not None and not max(d) <= a.Tmean:
        print('FAIL: mean temperature history differs by more than %g' % a.Tmean); ok = False
    res = max(abs(r) for r in bp['relResidual'])
    print('parallel energy balance: largest relative residual %.3g (last row %.3g); particles'
          ' stored %.6g J (serial %.6g J), fluid %.6g J (serial %.6g J), in %.6g J'
          % (res, abs(bp['relResidual'][-1]), bp['E_particles'][-1], bs['E_particles'][-1],
             bp['E_fluid'][-1], bs['E_fluid'][-1], bp['E_in'][-1]))
    if a.heat is not None and not res <= a.heat:
        print('FAIL: energy balance residual above %g' % a.heat); ok = False


def history(case):
    """The contact histories at the last time, keyed by (gid, kind, other, tri): the shear
    and rolling springs and vn0 (the cloud's contact fields, one list per particle)."""
    last = foamio.time_dirs(case)[-1]
    cloud = os.path.join(case, last, 'lagrangian', 'thermalDEMCloud')
    field = lambda name: foamio.read_list_of_lists(os.path.join(cloud, 'contact' + name))
    ids = [int(x) for x in foamio.read_list(os.path.join(cloud, 'id'))]
    kind, other, tri = field('Kind'), field('Other'), field('Tri')
    shear, roll, vn0 = field('Shear'), field('Roll'), field('Vn0')
    out = {}
    for k, gid in enumerate(ids):
        for e in range(len(kind[k])):
            key = (gid, int(kind[k][e]), int(other[k][e]), int(tri[k][e]))
            out[key] = list(shear[k][e]) + list(roll[k][e]) + [vn0[k][e]]
    return out


if a.history is not None:
    hs, hp = history(a.serial), history(a.parallel)
    if set(hs) != set(hp):
        print('FAIL: contact histories: %d contacts serial, %d parallel, %d in both'
              % (len(hs), len(hp), len(set(hs) & set(hp))))
        ok = False
    else:
        big = [max(abs(v[c]) for v in hs.values()) or 1.0 for c in range(7)]
        dev = max(abs(hp[k][c] - hs[k][c]) / big[c] for k in hs for c in range(7))
        print('contact histories: %d contacts in both runs; states differ by at most %.3g of '
              'the largest' % (len(hs), dev))
        if not dev <= a.history:
            print('FAIL: contact states differ by more than %g' % a.history); ok = False
print('PASS' if ok else 'FAIL')
sys.exit(0 if ok else 1)
