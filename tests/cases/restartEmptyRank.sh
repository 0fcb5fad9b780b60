#!/usr/bin/env bash
# A decomposed restart where one rank holds no particle: singleParticleHeating (one held
# particle) on 2 ranks, run to 0.5 s, then continued to 1 s from the processor folders.
# The empty rank has no positions file of its own; it must take the restart branch with the
# other rank (before the fix the two ranks read different files collectively and Open MPI
# aborted with MPI_ERR_TRUNCATE). Checks: the continuation reaches 1 s, says it restarts the
# particle, and the reconstructed cloud at 1 s holds that one particle.
#   restartEmptyRank.sh <workdir>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work=$1
source "$here/../../etc/bashrc"
rm -rf "$work"; mkdir -p "$(dirname "$work")"
cp -r "$here/../../tutorials/singleParticleHeating" "$work"
cd "$work"
foamDictionary -entry endTime -set 0.5 system/controlDict > /dev/null
blockMesh > log.blockMesh 2>&1
decomposePar > log.decomposePar 2>&1
mpirun -np 2 thermalDEMFoam -parallel > log.first 2>&1 || { tail -20 log.first; exit 1; }
for p in 0 1; do
    if [ -f processor$p/0.5/lagrangian/thermalDEMCloud/coordinates ] \
       || [ -f processor$p/0.5/lagrangian/thermalDEMCloud/positions ]; then
        echo "processor$p holds the particle"
    else
        echo "processor$p: no positions file (the empty rank)"; empty=$p
    fi
done
[ -n "${empty:-}" ] || { echo "FAIL: no rank is empty; the test does not test what it says"; exit 1; }
foamDictionary -entry endTime -set 1 system/controlDict > /dev/null
mpirun -np 2 thermalDEMFoam -parallel > log.restart 2>&1 || { tail -20 log.restart; echo "FAIL: the restart stopped"; exit 1; }
grep -q '^Time = 1$' log.restart || { echo "FAIL: the restart did not reach 1 s"; exit 1; }
grep -q 'restarting 1 particles' log.restart || { echo "FAIL: the restart did not read the particle"; exit 1; }
reconstructPar -latestTime > log.reconstructPar 2>&1
n=$(python3 -c "import foamio; print(len(foamio.read_list('1/lagrangian/thermalDEMCloud/id')))")
[ "$n" = 1 ] || { echo "FAIL: $n particles at 1 s, expected 1"; exit 1; }
echo "PASS: restarted on 2 ranks with an empty rank, 1 particle at 1 s"
