#!/usr/bin/env python3
"""The coupling panel of the stability map: a suspended lattice's collective mode.

Glass spheres (d 1 mm, 2500 kg/m3) on a cubic lattice at fluid fraction alpha, one layer per
cell, fill a column one cell across between a distributor and a screen without touching
anything; water flows up through them at 1.01 times the superficial velocity U_s that holds
them (Brown-Lawler drag with chi 4.75, model A: beta U_s/alpha^2 = buoyant weight). The
lattice then relaxes, as one body, to a small rising velocity v_eq. With the fluid's
response frozen over the CFD step dt (collectiveResponse no) the relaxation is amplified per
step by g = e - (1 - e)(1/alpha^2 - 1), e = exp(-beta dt/m): it fails (|g| > 1) above
    dt_pred = -(m/beta) ln(1 - 2 alpha^2)
(libthermalDEM/dem/collectiveResponse.hpp). With the response applied at every DEM step
(collectiveResponse yes, the default) it must not fail at any dt.

    couplingPanel.py [--alpha A] [--ratios r1,r2,...] [--response yes|no|both] [--dir D]

Each run: dt = ratio * dt_pred, 24 CFD steps (at least 0.024 s), the lattice's mean
velocity after each step. Blow-up measure: the amplification per step of |v - v_eq|, the
geometric mean over the steps after the first; v_eq from a run at dt_pred/20. Prints one line
per run and writes couplingPanel.csv. Needs thermalDEMFoam on PATH (source etc/bashrc).
"""
import argparse, math, os, re, shutil, subprocess, sys

HERE = os.path.dirname(os.path.abspath(__file__))
D, RHO_P, RHO, NU, G, CHI = 1e-3, 2500.0, 1000.0, 1e-6, 9.81, 4.75
LAYERS = 12
DEM_DT = 5e-6                       # demDeltaT of case/constant/thermalDEMProperties


def brown_lawler_beta(eps, slip):
    """Brown & Lawler (2003) drag coefficient with the eps^(1 - chi) voidage function [kg/s]
    (the same law as libthermalDEM/exchange/drag.hpp, seed eqs. 7-8)."""
    Re = eps * D * slip / NU
    cdre = 24 * (1 + 0.150 * Re ** 0.681) + 0.407 * Re * Re / (Re + 8710.0)
    return math.pi / 8 * RHO * D * NU * eps ** (1 - CHI) * cdre


def equilibrium(alpha):
    """U_s with beta(U_s/alpha) U_s/alpha^2 = (rho_p - rho) V_p g, and m/beta there."""
    Vp = math.pi / 6 * D ** 3
    W = (RHO_P - RHO) * Vp * G
    lo, hi = 1e-9, 1.0
    for _ in range(200):
        Us = 0.5 * (lo + hi)
        if brown_lawler_beta(alpha, Us / alpha) * Us / alpha ** 2 > W:
            hi = Us
        else:
            lo = Us
    return Us, RHO_P * Vp / brown_lawler_beta(alpha, Us / alpha)


def make_case(d, alpha, dt, end, response, Uin):
    dt = max(1, round(dt / DEM_DT)) * DEM_DT      # a whole number of DEM steps
    s = D * (math.pi / 6 / (1 - alpha)) ** (1 / 3)
    w, H = 3 * s, LAYERS * s
    shutil.rmtree(d, ignore_errors=True)
    shutil.copytree(os.path.join(HERE, 'case'), d)
    open(os.path.join(d, 'system/blockMeshDict'), 'w').write(
        'FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }\n'
        'scale 1;\nvertices ((0 0 0) (%(w)r 0 0) (%(w)r %(H)r 0) (0 %(H)r 0) (0 0 %(w)r) '
        '(%(w)r 0 %(w)r) (%(w)r %(H)r %(w)r) (0 %(H)r %(w)r));\n'
        'blocks (hex (0 1 2 3 4 5 6 7) (1 %(n)d 1) simpleGrading (1 1 1));\n'
        'boundary\n(\n    inlet { type patch; faces ((1 5 4 0)); }\n'
        '    outlet { type patch; faces ((3 7 6 2)); }\n'
        '    sides { type wall; faces ((0 4 7 3) (2 6 5 1) (0 3 2 1) (4 5 6 7)); }\n);\n'
        % dict(w=w, H=H, n=2 * LAYERS))
    pts = [((i + 0.5) * s, (k + 0.5) * s, (j + 0.5) * s)
           for k in range(LAYERS) for i in range(3) for j in range(3)]
    with open(os.path.join(d, 'constant/particlePositions'), 'w') as f:
        f.write('FoamFile { version 2.0; format ascii; class vectorField; '
                'object particlePositions; }\n%d\n(\n' % len(pts))
        f.writelines('(%.12g %.12g %.12g)\n' % p for p in pts)
        f.write(')\n')
    sub = {'deltaT': '%.10g' % dt, 'endTime': '%.10g' % end}
    cd = open(os.path.join(d, 'system/controlDict')).read()
    for k, v in sub.items():
        cd = re.sub(r'\n%s .*' % k, '\n%s %s;' % (k, v), cd)
    open(os.path.join(d, 'system/controlDict'), 'w').write(cd)
    u = open(os.path.join(d, '0/U')).read().replace(
        'inlet  { type fixedValue; value uniform (0 0 0); }',
        'inlet  { type fixedValue; value uniform (0 %.10g 0); }' % Uin)
    open(os.path.join(d, '0/U'), 'w').write(u)
    with open(os.path.join(d, 'constant/thermalDEMProperties'), 'a') as f:
        f.write('collectiveResponse %s;\nallowUnstableCoupling yes;\n' % response)


def mean_velocities(d):
    out = []
    times = [t for t in os.listdir(d) if re.match(r'^[0-9.eE+-]+$', t) and float(t) > 0]
    for t in sorted(times, key=float):
        f = os.path.join(d, t, 'lagrangian', 'thermalDEMCloud', 'U')
        if not os.path.exists(f):
            continue
        text = open(f).read()
        body = text[text.index('(', text.index('}') + 1):]
        vs = [float(m.split()[1]) for m in re.findall(r'\(([^()]*)\)', body)]
        out.append((float(t), sum(vs) / len(vs)))
    return out


def run(d, alpha, dt, response, Uin, steps=24, tmin=0.024):
    make_case(d, alpha, dt, max(steps * dt, tmin), response, Uin)
    r = subprocess.run('blockMesh > log.blockMesh 2>&1 && thermalDEMFoam > log.thermalDEMFoam 2>&1',
                       shell=True, cwd=d)
    return r.returncode, mean_velocities(d)



def amplification(v, veq):
    dev = [abs(x - veq) for _, x in v]
    dev = [x for x in dev if x > 0]
    if len(dev) < 3:
        return float('nan')
    k = min(len(dev) - 1, 12)
    return (dev[k] / dev[1]) ** (1.0 / (k - 1))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--alpha', type=float, default=0.55)
    ap.add_argument('--ratios', default='0.25,0.5,0.71,1,1.41,2,4')
    ap.add_argument('--response', default='both')
    ap.add_argument('--dir', default=os.path.join(HERE, 'runs'))
    a = ap.parse_args()
    Us, tau = equilibrium(a.alpha)
    dtp = -tau * math.log(1 - 2 * a.alpha ** 2)
    Uin = 1.01 * Us
    print('alpha %.3f: U_s %.5g m/s, m/beta %.4g s, predicted limit dt_pred %.4g s; inlet %.5g m/s'
          % (a.alpha, Us, tau, dtp, Uin))
    rc, ref = run(os.path.join(a.dir, 'reference'), a.alpha, round(dtp / 20 / DEM_DT) * DEM_DT, 'yes', Uin, steps=400)
    veq = ref[-1][1]
    print('v_eq %.5g m/s (reference run at dt_pred/20, %d steps)' % (veq, len(ref)))
    rows = []
    for resp in (['no', 'yes'] if a.response == 'both' else [a.response]):
        for ratio in [float(x) for x in a.ratios.split(',')]:
            dt = max(1, round(ratio * dtp / DEM_DT)) * DEM_DT
            rc, v = run(os.path.join(a.dir, '%s_%g' % (resp, ratio)), a.alpha, dt, resp, Uin)
            gm = amplification(v, veq)
            g_pred = math.exp(-dt / tau) - (1 - math.exp(-dt / tau)) * (1 / a.alpha ** 2 - 1)
            rows.append((resp, ratio, dt, gm, g_pred if resp == 'no' else float('nan'), rc))
            print('collectiveResponse %-3s dt/dt_pred %5.2f dt %.4g s: |g| measured %.3f '
                  '(frozen-response theory %.3f)%s' % (resp, ratio, dt, gm, abs(g_pred),
                                                         '' if rc == 0 else ' run stopped'))
    with open(os.path.join(HERE, 'couplingPanel.csv'), 'w') as f:
        f.write('# alpha %.3f dt_pred %.6g s m/beta %.6g s v_eq %.6g m/s\n' % (a.alpha, dtp, tau, veq))
        f.write('collectiveResponse,ratio,dt,g_measured,g_theory,rc\n')
        for r in rows:
            f.write('%s,%g,%.6g,%.6g,%.6g,%d\n' % r)


if __name__ == '__main__':
    main()
