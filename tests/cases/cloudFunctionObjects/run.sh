#!/usr/bin/env bash
# OpenFOAM's cloudInfo and vtkCloud function objects on the solver's cloud: heatingBed for
# 4 steps with both in its controlDict, then check.py on what they wrote.
#   run.sh <workdir> [parallel]      (parallel: decomposed on 2 ranks)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work=$1
mode=${2:-serial}
source "$here/../../../etc/bashrc"
rm -rf "$work"; mkdir -p "$(dirname "$work")"
cp -r "$here/../heatingBed" "$work"
cd "$work"
sed -i 's/^endTime .*/endTime         0.004;/; s/^writeInterval .*/writeInterval   0.002;/' \
    system/controlDict
cat "$here/functions" >> system/controlDict
blockMesh > log.blockMesh 2>&1 || { tail -20 log.blockMesh; exit 1; }
if [ "$mode" = parallel ]; then
    cp "$here/../parallelBed/system/decomposeParDict" system/
    decomposePar > log.decomposePar 2>&1 || { tail -20 log.decomposePar; exit 1; }
    mpirun -np 2 thermalDEMFoam -parallel > log.thermalDEMFoam 2>&1 \
        || { tail -30 log.thermalDEMFoam; exit 1; }
else
    thermalDEMFoam > log.thermalDEMFoam 2>&1 || { tail -30 log.thermalDEMFoam; exit 1; }
fi
python3 "$here/check.py" "$work"
