#!/usr/bin/env python3
"""Write constant/particlePositions (the settled bed) as the cloud of the start time,
<case>/0/lagrangian/thermalDEMCloud: at rest, d = 1.5 mm, T = 25 C. The solver starts from
it exactly as from the positions file (its restart path), and ParaView's OpenFOAM reader then
shows the particles at t = 0 as well (the snapshot at 0 s).

    python3 scripts/initialCloud.py <case>
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
import lfb  # noqa: E402

D, T0 = 0.0015, 298.15
NX, DX, DY = 17, 0.003, 0.003       # the blockMesh: 17 x 250 x 1 cells of 3 mm


def header(cls, obj):
    return ('FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       %s;\n'
            '    location    "0/lagrangian/thermalDEMCloud";\n    object      %s;\n}\n'
            % (cls, obj))


def main():
    case = sys.argv[1]
    x = lfb.foamio.read_list(os.path.join(case, 'constant', 'particlePositions'))
    n = len(x)
    out = os.path.join(case, '0', 'lagrangian', 'thermalDEMCloud')
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, 'positions'), 'w') as f:
        f.write(header('Cloud<passiveParticle>', 'positions'))
        f.write('%d\n(\n' % n)
        for p in x:
            cell = min(int(p[0] / DX), NX - 1) + NX * int(p[1] / DY)
            f.write('(%.9g %.9g %.9g) %d\n' % (p[0], p[1], p[2], cell))
        f.write(')\n')
    for name, cls, value in (('U', 'vectorField', '(0 0 0)'),
                             ('omega', 'vectorField', '(0 0 0)'),
                             ('d', 'scalarField', repr(D)),
                             ('T', 'scalarField', repr(T0))):
        with open(os.path.join(out, name), 'w') as f:
            f.write(header(cls, name) + '%d{%s}\n' % (n, value))
    with open(os.path.join(out, 'id'), 'w') as f:
        f.write(header('labelField', 'id') + '%d\n(\n%s\n)\n'
                % (n, '\n'.join(str(i) for i in range(n))))
    print('initialCloud: %d particles at rest, T %g K -> %s' % (n, T0, out))


if __name__ == '__main__':
    main()
