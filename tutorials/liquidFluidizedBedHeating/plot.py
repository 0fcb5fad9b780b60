#!/usr/bin/env python3
"""Plots of a run of this tutorial (matplotlib, PNG into <case>/plots/):

  outletTemperature.png   normalised outlet temperature (seed eq. 16) against time in the
                          heating and in the cooling period (the seed's Fig. 2a, 2b), and T_o
  bed.png                 mean particle temperature, bed porosity, mean h, mean Re_p
                          (postProcessing/thermalDEM/0/bed.dat)

    python3 plot.py <case>
"""
import os
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lfb  # noqa: E402

SWITCH = 15.0   # inlet switches from 100 C to 25 C [s]


def normalised(t, T):
    """Seed eq. 16 over one period: (T - T_min)/(T_max - T_min)."""
    lo, hi = min(T), max(T)
    return [(x - lo) / (hi - lo) if hi - lo > 1e-12 else 0.0 for x in T]


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else 'run'
    out = os.path.join(case, 'plots')
    os.makedirs(out, exist_ok=True)

    t, To = lfb.outlet_temperature(case)
    heat = [(a, b) for a, b in zip(t, To) if a <= SWITCH]
    cool = [(a - SWITCH, b) for a, b in zip(t, To) if a > SWITCH]

    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    for k, (name, data) in enumerate((('heating (inlet 100 C)', heat),
                                      ('cooling (inlet 25 C)', cool))):
        if len(data) > 1:
            ax[k].plot([a for a, _ in data], normalised(None, [b for _, b in data]), 'r-'
                       if k == 0 else 'b-')
        else:
            ax[k].text(0.5, 0.5, 'not run', ha='center', transform=ax[k].transAxes)
        ax[k].set_xlabel('time in the period [s]')
        ax[k].set_ylabel('T_o,norm [-]')
        ax[k].set_title('%s) %s' % ('ab'[k], name))
        ax[k].set_xlim(0, SWITCH)
        ax[k].set_ylim(-0.05, 1.05)
        ax[k].grid(alpha=0.3)
    ax[2].plot(t, [x - 273.15 for x in To], 'k-')
    ax[2].set_xlabel('time [s]')
    ax[2].set_ylabel('outlet temperature T_o [C]')
    ax[2].set_title('c) outlet temperature (areaAverage)')
    ax[2].grid(alpha=0.3)
    fig.suptitle('liquidFluidizedBedHeating: 2244 Al spheres, water at 0.187 m/s (seed Fig. 2)')
    fig.tight_layout()
    fig.savefig(os.path.join(out, 'outletTemperature.png'), dpi=120)

    bed = lfb.read_bed(case)
    every = max(1, len(bed['time']) // 3000)
    tb = bed['time'][::every]
    panels = (('Tp_mean', 'mean particle temperature [C]', -273.15),
              ('porosity', 'bed porosity (particle-averaged) [-]', 0),
              ('h_mean', 'mean h [W/(m2 K)]', 0),
              ('Re_mean', 'mean Re_p [-]', 0))
    fig, ax = plt.subplots(1, 4, figsize=(16, 3.8))
    for a, (key, label, shift) in zip(ax, panels):
        a.plot(tb, [v + shift for v in bed[key][::every]], 'k-', lw=0.8)
        a.set_xlabel('time [s]')
        a.set_ylabel(label)
        a.grid(alpha=0.3)
    fig.suptitle('bed statistics (postProcessing/thermalDEM/0/bed.dat)')
    fig.tight_layout()
    fig.savefig(os.path.join(out, 'bed.png'), dpi=120)
    print('plot.py: wrote %s/outletTemperature.png and %s/bed.png' % (out, out))


if __name__ == '__main__':
    main()
