#!/usr/bin/env python3
"""Write the particle centres of a case's last lagrangian output as a vectorField
(constant/particlePositions of the tutorial), and print the settled bed's state.

    python3 scripts/cloudToPositions.py <case> <output file>
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'scripts'))
import foamio  # noqa: E402


def main():
    case, out = sys.argv[1], sys.argv[2]
    last = foamio.time_dirs(case)[-1]
    cloud = os.path.join(case, last, 'lagrangian', 'thermalDEMCloud')
    x = foamio.read_positions(os.path.join(cloud, 'positions'))
    u = foamio.read_list(os.path.join(cloud, 'U'))
    umax = max(math.sqrt(a * a + b * b + c * c) for a, b, c in u)
    urms = math.sqrt(sum(a * a + b * b + c * c for a, b, c in u) / len(u))
    ys = sorted(p[1] for p in x)
    top = sum(ys[-20:]) / 20 + 0.00075
    with open(out, 'w') as f:
        f.write('FoamFile\n{\n    version     2.0;\n    format      ascii;\n'
                '    class       vectorField;\n    object      particlePositions;\n}\n')
        f.write('// The settled bed: particle centres at t = %s s of the settling run\n'
                '// (Allrun.settle: scripts/placeParticles.py, then thermalDEMFoam with no\n'
                '// inflow). Particles at rest there: |u| max %.3g m/s, rms %.3g m/s.\n'
                % (last, umax, urms))
        f.write('%d\n(\n' % len(x))
        for p in x:
            f.write('(%.9g %.9g %.9g)\n' % p)
        f.write(')\n')
    print('cloudToPositions: %d particles at t = %s s, |u| max %.3g m/s, rms %.3g m/s, '
          'bed top (mean of the 20 highest) %.4f m -> %s'
          % (len(x), last, umax, urms, top, out))


if __name__ == '__main__':
    main()
