#!/usr/bin/env python3
"""Table and plots of the heat-transfer-coefficient sweep (the seed's Figs. 5 and 6).

For each run (one inlet velocity): the mean particle h, the mean particle void fraction
(bed.dat 'porosity') and the mean Re_p, averaged over t >= --from; the bed porosity from the
bed height (1 - N V_p / (W t H), H = mean height of the 20 highest centres + r); the
equilibrium voidage of a homogeneous bed with the same drag law (Brown-Lawler, chi 4.75, model
A: F_D = eps (rho_p - rho_f) V_p g), computed here (scipy's brentq), independently of the library;
Richardson-Zaki's (n = 2.484, U_t = 0.2272 m/s); and the paper's values. Writes sweep.csv,
then plots.py draws h_vs_porosity.png and h_vs_Re.png from it.
"""
import argparse
import csv
import math
import os
import sys

from scipy.optimize import brentq

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts'))
import foamio
import plots

d, rho_p, rho_f, nu, g = 1.5e-3, 2700.0, 1000.0, 1e-6, 9.81
W, thick, N = 0.051, 0.0015, 2244
paper = {0.08: (0.75, 2300.0), 0.12: (0.85, 4200.0), 0.16: (0.92, 6092.0)}


def brown_lawler_cd(Re):
    return 24 / Re * (1 + 0.150 * Re ** 0.681) + 0.407 / (1 + 8710 / Re)


def equilibrium_voidage(U, chi=4.75):
    """eps with drag (seed eqs. 7-8, superficial slip U, u_f = U/eps) = eps (rho_p-rho_f) V g."""
    V = math.pi / 6 * d ** 3

    def residual(eps):
        Re = U * d / nu
        F = brown_lawler_cd(Re) / 8 * math.pi * rho_f * d ** 2 * U ** 2 * eps ** (-chi)
        return F - eps * (rho_p - rho_f) * V * g
    if residual(1.0) > 0:
        return 1.0
    return brentq(residual, 0.3, 1.0, xtol=1e-14)


def richardson_zaki(U, Ut=0.2272, n=2.484):
    return min(1.0, (U / Ut) ** (1 / n))


ap = argparse.ArgumentParser()
ap.add_argument('--from', dest='t0', type=float, default=0.0)
ap.add_argument('runs', nargs='+')
args = ap.parse_args()
rows = []
for run in args.runs:
    U = float(os.path.basename(run.rstrip('/'))[1:])
    bed = foamio.read_bed(run)
    k = [i for i, t in enumerate(bed['time']) if t >= args.t0]
    mean = lambda c: sum(bed[c][i] for i in k) / len(k)
    last = foamio.time_dirs(run)[-1]
    x = foamio.read_list(os.path.join(run, last, 'lagrangian', 'thermalDEMCloud', 'position'))
    top = sorted(p[1] for p in x)[-20:]
    H = sum(top) / len(top) + d / 2
    eps_height = 1 - len(x) * math.pi / 6 * d ** 3 / (W * thick * H)
    rows.append(dict(U=U, t_from=args.t0, t_end=bed['time'][-1], h=mean('h_mean'),
                     porosity=mean('porosity'), Re=mean('Re_mean'), bed_height=H,
                     porosity_height=eps_height, eps_equilibrium=equilibrium_voidage(U),
                     eps_RZ=richardson_zaki(U), particles=len(x),
                     paper_porosity=paper.get(U, (float('nan'),))[0],
                     paper_h=paper.get(U, (0, float('nan')))[1]))
rows.sort(key=lambda r: r['U'])
with open(os.path.join(here, 'sweep.csv'), 'w', newline='') as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader()
    w.writerows(rows)
print('%6s %9s %9s %8s %9s %9s %9s %8s %9s %8s' % ('U', 'h', 'paper h', 'Re_p', 'eps_part',
      'eps_bed', 'eps_eq', 'eps_RZ', 'paper eps', 'bed/eq'))
for r in rows:
    print('%6.3f %9.0f %9.0f %8.1f %9.4f %9.4f %9.4f %8.4f %9.2f %+7.1f%%' % (
        r['U'], r['h'], r['paper_h'], r['Re'], r['porosity'], r['porosity_height'],
        r['eps_equilibrium'], r['eps_RZ'], r['paper_porosity'],
        100 * (r['porosity_height'] / r['eps_equilibrium'] - 1)))
plots.plot(os.path.join(here, 'sweep.csv'), here)
