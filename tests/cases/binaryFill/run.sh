#!/usr/bin/env bash
# The fill of two kinds with size distributions, as placed: the case run frozen for one step,
# then check.py (counts, overlaps, the box, the sizes' laws).   run.sh <workdir>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work=$1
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
