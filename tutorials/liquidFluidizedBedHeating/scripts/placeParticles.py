#!/usr/bin/env python3
"""Random, non-overlapping initial positions for the settling run (plain Python, no numpy).

2244 spheres of d = 1.5 mm in the slab 0.051 m (x) by 0.0015 m (z): centres on the mid-plane
z = 0.75 mm (the slab is one diameter thick), x and y by random sequential addition in
0 < y < ymax with a gap of 2 % of d to each other and to the walls. The seed makes it
reproducible. Written as an OpenFOAM vectorField (like DPMFoam's kinematicCloudPositions).

    python3 scripts/placeParticles.py <output file> [n] [ymax] [seed]
"""
import random
import sys

W, THICK, D = 0.051, 0.0015, 0.0015


def place(n, ymax, seed):
    rng = random.Random(seed)
    dmin = 1.02 * D
    lo_x, hi_x = 0.51 * D + 0.0, W - 0.51 * D
    lo_y, hi_y = 0.51 * D, ymax - 0.51 * D
    cell = dmin
    grid = {}
    pts = []
    tries = 0
    while len(pts) < n:
        tries += 1
        if tries > 200 * n:
            raise SystemExit('placeParticles: could not place %d particles below y = %g m '
                             '(placed %d); raise ymax' % (n, ymax, len(pts)))
        x, y = rng.uniform(lo_x, hi_x), rng.uniform(lo_y, hi_y)
        i, j = int(x / cell), int(y / cell)
        ok = True
        for a in (i - 1, i, i + 1):
            for b in (j - 1, j, j + 1):
                for (u, v) in grid.get((a, b), ()):
                    if (u - x) ** 2 + (v - y) ** 2 < dmin * dmin:
                        ok = False
                        break
                if not ok:
                    break
            if not ok:
                break
        if ok:
            grid.setdefault((i, j), []).append((x, y))
            pts.append((x, y))
    return pts


def main():
    out = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 2244
    ymax = float(sys.argv[3]) if len(sys.argv) > 3 else 0.18
    seed = int(sys.argv[4]) if len(sys.argv) > 4 else 6
    pts = place(n, ymax, seed)
    with open(out, 'w') as f:
        f.write('FoamFile\n{\n    version     2.0;\n    format      ascii;\n'
                '    class       vectorField;\n    object      %s;\n}\n' % out.split('/')[-1])
        f.write('// %d random positions below y = %g m (scripts/placeParticles.py, seed %d)\n'
                % (n, ymax, seed))
        f.write('%d\n(\n' % n)
        for x, y in pts:
            f.write('(%.9g %.9g %.9g)\n' % (x, y, 0.5 * THICK))
        f.write(')\n')
    print('placeParticles: %d particles in 0 < y < %g m, area fraction %.3f -> %s'
          % (n, ymax, n * 3.14159265 * D * D / 4 / (W * ymax), out))


if __name__ == '__main__':
    main()
