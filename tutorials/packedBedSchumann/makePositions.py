#!/usr/bin/env python3
"""constant/particlePositions: a simple-cubic lattice of touching 1.5 mm spheres, 8 x 8 in the
12 x 12 mm cross-section and 100 layers (150 mm) high, so that every 1.5 mm cell of the mesh
holds one layer and the fluid fraction is 1 - pi/6 in every bed cell."""
d = 1.5e-3
pts = [((i + 0.5) * d, (j + 0.5) * d, (k + 0.5) * d)
       for k in range(100) for j in range(8) for i in range(8)]
with open('constant/particlePositions', 'w') as f:
    f.write('FoamFile\n{\n    version     2.0;\n    format      ascii;\n'
            '    class       vectorField;\n    object      particlePositions;\n}\n')
    f.write('%d\n(\n' % len(pts))
    f.writelines('(%.6e %.6e %.6e)\n' % p for p in pts)
    f.write(')\n')
