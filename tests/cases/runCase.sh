#!/usr/bin/env bash
# Run a case-level test: copy tests/cases/<case> to <workdir>, mesh it, run thermalDEMFoam,
# then the case's own check.py on the result.   runCase.sh <case> <workdir> [solver args]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
case=$1; work=$2; shift 2
source "$here/../../etc/bashrc"
rm -rf "$work"; mkdir -p "$(dirname "$work")"
cp -r "$here/$case" "$work"
cd "$work"
blockMesh > log.blockMesh 2>&1 || { tail -20 log.blockMesh; exit 1; }
if ! thermalDEMFoam "$@" > log.thermalDEMFoam 2>&1; then
    tail -30 log.thermalDEMFoam; exit 1
fi
python3 "$here/$case/check.py" "$work"
