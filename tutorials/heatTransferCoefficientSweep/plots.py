#!/usr/bin/python3
"""h against porosity and against Re_p, from sweep.csv alone (sweep.py calls it).

    plots.py [sweep.csv] [output folder]     (default: this folder's)

h_vs_porosity.png: our mean particle h against the mean particle void fraction and against the
bed porosity from the bed height, beside the seed's Fig. 5 values; h_vs_Re.png: our h against
the mean Re_p (the seed's Fig. 6 gives no Re_p values to put beside it). Both h axes start at
0, so that a change of 2 % looks like one; each point is labelled with its inlet velocity, no label over another;
legends below the axes.
"""
import csv
import math
import os
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, '..', 'scripts'))
from plotLabels import place_labels     # noqa: E402


def read(path):
    with open(path, newline='') as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def finish(fig, ax, xlabel, fname, out, hmax, labels, obstacles=()):
    ax.set_xlabel(xlabel)
    ax.set_ylabel('mean particle heat transfer coefficient h [W/(m$^2$ K)]')
    ax.set_ylim(0, 1.15 * hmax)
    ax.grid(alpha=0.3)
    ax.legend(loc='upper center', bbox_to_anchor=(0.5, -0.16), ncol=1, frameon=False,
              fontsize=9)
    fig.tight_layout()
    # the labels keep clear of the lines too: points along each drawn line as obstacles
    along = [(x0 + f * (x1 - x0), y0 + f * (y1 - y0)) for line in ax.get_lines()
             for (x0, y0), (x1, y1) in zip(line.get_xydata()[:-1], line.get_xydata()[1:])
             for f in np.linspace(0, 1, 12)]
    place_labels(ax, labels, list(obstacles) + along, fontsize=8,
                 angles=(90, -90, 60, 120, -60, -120, 0, 180))
    fig.savefig(os.path.join(out, fname), dpi=110)
    plt.close(fig)


def plot(csv_path, out):
    rows = read(csv_path)
    us = [r['U'] for r in rows]
    h = [r['h'] for r in rows]
    paper = [r for r in rows if not math.isnan(r['paper_h'])]
    hmax = max(h + [r['paper_h'] for r in paper])

    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    ax.plot([r['porosity'] for r in rows], h, 'o-', color='tab:blue',
            label='thermalDEMFoam (Gunn): h against the mean particle void fraction')
    ax.plot([r['porosity_height'] for r in rows], h, 'v:', color='tab:blue',
            label='thermalDEMFoam (Gunn): h against the porosity from the bed height')
    ax.plot([r['paper_porosity'] for r in paper], [r['paper_h'] for r in paper], 's--',
            color='tab:red', label="the seed's Fig. 5 (its porosity)")
    labels = [(r['porosity'], r['h'], '%.3g m/s' % r['U']) for r in rows]
    labels += [(r['paper_porosity'], r['paper_h'], '%.3g m/s' % r['U']) for r in paper]
    finish(fig, ax, 'porosity [-]', 'h_vs_porosity.png', out, hmax, labels,
           [(r['porosity_height'], r['h']) for r in rows])

    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    ax.plot([r['Re'] for r in rows], h, 'o-', color='tab:blue', label='thermalDEMFoam (Gunn)')
    ax.set_xlim(0, 1.1 * max(r['Re'] for r in rows))
    finish(fig, ax, 'mean particle Reynolds number Re$_p$ [-]', 'h_vs_Re.png', out, hmax,
           [(r['Re'], r['h'], '%.3g m/s' % r['U']) for r in rows])
    print('plots.py: wrote h_vs_porosity.png, h_vs_Re.png in %s' % out)


if __name__ == '__main__':
    plot(sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, 'sweep.csv'),
         sys.argv[2] if len(sys.argv) > 2 else here)
