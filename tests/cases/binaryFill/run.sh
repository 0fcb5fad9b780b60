#!/usr/bin/env bash
# The fill of two kinds with size distributions, as placed: the case run frozen for one step,
# then check.py (counts, overlaps, the box, the sizes' laws). parallel: also on 2 ranks
# (split in x), reconstructed, every sphere's centre, diameter and kind identical to the
# serial fill's, by id (the same seed gives the same bed on any number of ranks).
#   run.sh <workdir> [parallel]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work=$1; mode=${2:-serial}
source "$here/../../../etc/bashrc"
rm -rf "$work"; mkdir -p "$(dirname "$work")"
cp -r "$here" "$work"
cd "$work"
sed -i 's/^endTime .*/endTime         0.001;/; s/^writeInterval .*/writeInterval   0.001;/' system/controlDict
perl -0pi -e 's/\nparticles\n\{\n/\nparticles\n{\n    frozen yes;\n/' constant/thermalDEMProperties
[ "$(grep -c '^    frozen yes;' constant/thermalDEMProperties)" = 1 ] \
    || { echo "FAIL: could not freeze the bed"; exit 1; }
blockMesh > log.blockMesh 2>&1 || { tail -20 log.blockMesh; exit 1; }
thermalDEMFoam > log.thermalDEMFoam 2>&1 || { tail -30 log.thermalDEMFoam; exit 1; }
python3 "$here/check.py" "$work"
[ "$mode" = parallel ] || exit 0
par="$work.ranks2"; rm -rf "$par"; mkdir "$par"
cp -r 0 constant system "$par"/; cd "$par"
cp "$here/../parallelBed/system/decomposeParDict" system/
decomposePar > log.decomposePar 2>&1 || { tail -20 log.decomposePar; exit 1; }
mpirun -np 2 thermalDEMFoam -parallel > log.thermalDEMFoam 2>&1 || { tail -30 log.thermalDEMFoam; exit 1; }
reconstructPar -latestTime > log.reconstructPar 2>&1 || { tail -20 log.reconstructPar; exit 1; }
python3 - "$work" "$par" <<'PY2'
import os, sys
sys.path.insert(0, os.path.join(os.environ['THERMALDEM_PROJECT'], 'tutorials', 'scripts'))
import foamio
def bed(case):
    c = os.path.join(case, '0.001', 'lagrangian', 'thermalDEMCloud')
    ids = [int(i) for i in foamio.read_list(os.path.join(c, 'id'))]
    cols = [foamio.read_list(os.path.join(c, f)) for f in ('position', 'd', 'kind')]
    return {i: tuple(tuple(v) if isinstance(v, list) else v for v in row) for i, *row in zip(ids, *cols)}
a, b = bed(sys.argv[1]), bed(sys.argv[2])
ranks = [len(bed(os.path.join(sys.argv[2], 'processor%d' % r))) for r in (0, 1)]
print('spheres per rank: %s' % ranks)
if min(ranks) == 0:
    sys.exit('FAIL: one rank holds no sphere (the split tests nothing)')
same = sum(1 for i in a if b.get(i) == a[i])
print('2 ranks: %d of %d spheres at the serial fill\'s centre, diameter and kind' % (same, len(a)))
sys.exit(0 if same == len(a) == len(b) else 1)
PY2
