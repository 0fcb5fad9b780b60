#!/usr/bin/env python3
"""Check of the wallNusseltTemperature boundary condition on the lumped air slab.

    check.py <case> [--reference <case>]

The case (this folder, run): one cell of air, L = 2 um thick between two walls at Twall,
initially at T0, in plug flow along the walls. Lumped (cell Biot number h (L/2)/kappa = 6e-4),
so the slab's mean temperature follows

    T(t) = Twall + (T0 - Twall) exp(-t/tau),   tau = rho Cp V/(h_w A),   A/V = 2/L,

with h_w = Nu_w kappa/D, Nu_w = a Re_D^b Pr^c, computed here from the case's dictionaries,
independently of the solver and of libthermalDEM. Checks:

1. the h_w the condition logs equals ours (relative 1e-9; the log prints 12 digits);
2. exactness of the discretisation: one cell with the mixed condition is the lumped ODE with
   h_eff = 1/(1/h_w + (L/2)/kappa) (h_w in series with the half cell's conduction), and
   Euler implicit gives theta_n = (1 + dt/tau_eff)^-n exactly; measured theta against it to
   relative 1e-9 (linear solver tolerance 1e-14, 15 written digits);
3. the physics: the decay rate (least-squares slope of ln theta against t) against 1/tau, and
   theta(t) against exp(-t/tau) at every write. The two known deviations are the cell Biot
   number (the rate is 1/(tau (1 + Bi))) and Euler's step (rate ln(1 + dt/tau_eff)/dt, short by
   dt/(2 tau)); together 9e-4 of the rate here. Tolerance 2e-3 on the rate, 2e-3 t/tau on
   theta(t) (the rate error accumulates linearly in time): a wrong exponent (0.42 for 0.53 is a
   factor 1.9 in h_w), a missing Pr^c factor (0.89) or a wrong wall area are far outside it;
4. the energy the walls took (E_in of postProcessing/thermalDEM/0/bed.dat, the solver's own
   boundary flux integral) against rho Cp V (T0 - Twall)(1 - exp(-t/tau)), same tolerance;
5. with --reference: this run (velocity from the field, no Uref) logged the same Uref and
   h_w as the reference run (Uref given) and ends at the same temperature (relative 1e-12).
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'tutorials', 'scripts'))
import foamio  # noqa: E402

# Geometry of system/blockMeshDict: one cell, L x Ly x Lz, walls at x = 0 and x = L
L = Ly = Lz = 2e-6
V = L * Ly * Lz
A = 2 * Ly * Lz


def number(path, key, default=None):
    """A plain-number entry 'key value;' of an OpenFOAM dictionary file (first occurrence)."""
    with open(path) as f:
        text = re.sub(r'//[^\n]*', '', f.read())
    m = re.search(r'(?m)^\s*%s\s+([-+\d.eE]+)\s*;' % re.escape(key), text)
    if not m:
        if default is None:
            raise KeyError('%s: no entry %s' % (path, key))
        return default
    return float(m.group(1))


def logged(case):
    """Uref and h_w from the condition's first-evaluation log line."""
    with open(os.path.join(case, 'log.thermalDEMFoam')) as f:
        for line in f:
            m = re.search(r'wallNusseltTemperature: patch walls of T: Uref (\S+) m/s, .* h_w (\S+) ',
                          line)
            if m:
                return float(m.group(1)), float(m.group(2))
    raise RuntimeError('%s: no wallNusseltTemperature h_w line in the log' % case)


def final_T(case):
    return foamio.read_internal_field(os.path.join(case, foamio.time_dirs(case)[-1], 'T'))


def main(argv):
    case = argv[1]
    ref = argv[argv.index('--reference') + 1] if '--reference' in argv else None
    tp = os.path.join(case, 'constant', 'transportProperties')
    nu, rho, Cp, kappa = (number(tp, k) for k in ('nu', 'rho', 'Cp', 'kappa'))
    Tfile = os.path.join(case, '0', 'T')
    Twall, b = number(Tfile, 'Twall'), number(Tfile, 'b')
    D, a, c = number(Tfile, 'D', 0.051), number(Tfile, 'a', 1.56), number(Tfile, 'c', 0.33)
    Uref = number(Tfile, 'Uref', -1.0)
    if Uref < 0:  # plug flow: the velocity of 0/U
        with open(os.path.join(case, '0', 'U')) as f:
            m = re.search(r'internalField\s+uniform\s+\(([^)]*)\)', f.read())
        Uref = math.sqrt(sum(float(x) ** 2 for x in m.group(1).split()))
    T0 = foamio.read_internal_field(os.path.join(case, '0', 'T'))
    dt = number(os.path.join(case, 'system', 'controlDict'), 'deltaT')

    ReD = Uref * D / nu
    Pr = nu * rho * Cp / kappa
    Nu = a * ReD ** b * Pr ** c
    h = Nu * kappa / D
    tau = rho * Cp * V / (h * A)
    Bi = h * (L / 2) / kappa
    heff = 1 / (1 / h + (L / 2) / kappa)
    taueff = rho * Cp * V / (heff * A)
    print('Re_D %.6g  Pr %.6g  Nu_w %.6g  h_w %.10g W/m2/K  tau %.6g s  Bi %.3g  dt/tau %.3g'
          % (ReD, Pr, Nu, h, tau, Bi, dt / tau))

    fails = []

    def check(name, measured, expected, tol):
        rel = measured / expected - 1
        ok = abs(rel) <= tol
        print('  %-34s measured %.12g expected %.12g rel %+.3e tol %.1e %s'
              % (name, measured, expected, rel, tol, 'ok' if ok else 'FAIL'))
        if not ok:
            fails.append(name)

    Ulog, hlog = logged(case)
    print('1. correlation')
    check('Uref [m/s]', Ulog, Uref, 1e-9)
    check('h_w [W/m2/K]', hlog, h, 1e-9)

    times = [t for t in foamio.time_dirs(case) if float(t) > 0]
    if len(times) < 5:
        raise RuntimeError('%s: only %d written times' % (case, len(times)))
    ts, thetas = [], []
    print('2./3. theta = (T - Twall)/(T0 - Twall)')
    for t in times:
        T = foamio.read_internal_field(os.path.join(case, t, 'T'))
        T = T[0] if isinstance(T, list) else T
        n = round(float(t) / dt)
        tn = n * dt
        theta = (T - Twall) / (T0 - Twall)
        ts.append(tn)
        thetas.append(theta)
        check('t=%s discrete (1+dt/tau_eff)^-n' % t, theta, (1 + dt / taueff) ** -n, 1e-9)
        check('t=%s analytic exp(-t/tau)' % t, theta, math.exp(-tn / tau), 2e-3 * tn / tau)
    rate = -sum(t * math.log(th) for t, th in zip(ts, thetas)) / sum(t * t for t in ts)
    predicted = math.log(1 + dt / taueff) / dt * tau - 1
    print('   rate: predicted deviation from 1/tau (Biot + Euler) %+.3e' % predicted)
    check('decay rate [1/s]', rate, 1 / tau, 2e-3)

    print('4. energy to the walls')
    bed = foamio.read_bed(case)
    tE = bed['time'][-1]
    check('E_in(t=%.6g) [J]' % tE, bed['E_in'][-1],
          -rho * Cp * V * (T0 - Twall) * (1 - math.exp(-tE / tau)), 2e-3)
    E0 = rho * Cp * V * T0
    with open(os.path.join(case, 'postProcessing', 'thermalDEM', '0', 'bed.dat')) as f:
        m = re.search(r'# start: E_fluid (\S+)', f.read())
    check('E_fluid(0) = rho Cp V T0 (geometry)', float(m.group(1)), E0, 1e-8)

    if ref:
        print('5. velocity from the field against Uref given (%s)' % ref)
        Uref_ref, href = logged(ref)
        check('Uref [m/s]', Ulog, Uref_ref, 1e-9)
        check('h_w [W/m2/K]', hlog, href, 1e-9)
        Tend, Tref = final_T(case), final_T(ref)
        check('T at the end [K]', (Tend[0] if isinstance(Tend, list) else Tend),
              (Tref[0] if isinstance(Tref, list) else Tref), 1e-12)

    if fails:
        print('FAIL: %d checks: %s' % (len(fails), ', '.join(fails)))
        return 1
    print('PASS')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
