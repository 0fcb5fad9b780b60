#!/usr/bin/env bash
# escapingBed: the bed carried out through the open outlet (escapePatches), then the checks
# of check.py. Modes:
#   serial     one rank
#   parallel   2 ranks split in x (parallelBed's decomposeParDict): the same checks, and the
#              particles left on both ranks
#   restart    0 -> 0.3 s in one go against 0 -> 0.2 s (150 particles gone by then) and a
#              restart to 0.3 s: every particle file at 0.3 s identical (17 digits)
#   refused    escapePatches removed: the run stops when the first particle is out of the
#              mesh, naming escapePatches, with its state written; escapePatches naming no
#              patch, or a DEM wall, stops before the first step naming the patches; one
#              name without parentheses (escapePatches outlet;) is taken as a list of one
#   run.sh <workdir> serial|parallel|restart|refused
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work=$1; mode=$2
source "$here/../../../etc/bashrc"
rm -rf "$work"; mkdir -p "$(dirname "$work")"
cp -r "$here" "$work"
cd "$work"
blockMesh > log.blockMesh 2>&1 || { tail -20 log.blockMesh; exit 1; }
props=constant/thermalDEMProperties
case $mode in
serial)
    thermalDEMFoam > log.thermalDEMFoam 2>&1 || { tail -30 log.thermalDEMFoam; exit 1; }
    python3 "$here/check.py" . ;;
parallel)
    cp "$here/../parallelBed/system/decomposeParDict" system/
    decomposePar > log.decomposePar 2>&1 || { tail -20 log.decomposePar; exit 1; }
    mpirun -np 2 thermalDEMFoam -parallel > log.thermalDEMFoam 2>&1 \
        || { tail -30 log.thermalDEMFoam; exit 1; }
    python3 "$here/check.py" . parallel
    left=$(grep -c "left through escapePatches" log.thermalDEMFoam || true)
    echo "escape events in the log: $left" ;;
restart)
    sed -i 's/^writeInterval .*/writeInterval   0.1;/; s/^writePrecision .*/writePrecision  17;/' \
        system/controlDict
    cp -r . ../restarted.$$
    thermalDEMFoam > log.thermalDEMFoam 2>&1 || { tail -30 log.thermalDEMFoam; exit 1; }
    r=../restarted.$$
    (cd $r && sed -i 's/^endTime .*/endTime         0.2;/' system/controlDict \
        && thermalDEMFoam > log.first 2>&1 \
        && sed -i 's/^endTime .*/endTime         0.3;/' system/controlDict \
        && thermalDEMFoam > log.second 2>&1) || { tail -30 $r/log.*; exit 1; }
    gone=$(grep "left through escapePatches" $r/log.first | tail -1 | sed 's/.*(\([0-9]*\) in all.*/\1/')
    status=0; n=0
    for f in $(cd 0.3/lagrangian/thermalDEMCloud && ls); do
        if cmp -s <(sed 1,/^}/d 0.3/lagrangian/thermalDEMCloud/$f) \
                  <(sed 1,/^}/d $r/0.3/lagrangian/thermalDEMCloud/$f); then n=$((n+1))
        else echo "FAIL: 0.3/lagrangian/thermalDEMCloud/$f differs after the restart"; status=1; fi
    done
    echo "$n cloud files identical at 0.3 s; ${gone:-0} particles had left before the restart at 0.2 s"
    [ "${gone:-0}" -gt 0 ] || { echo "FAIL: none had left before the restart (vacuous)"; status=1; }
    rm -rf $r
    [ $status = 0 ] && echo "PASS: bit for bit across the restart"
    exit $status ;;
refused)
    status=0
    check() {  # check <log> <exit status> <fragment>...
        local log=$1 rc=$2; shift 2
        [ "$rc" != 0 ] || { echo "FAIL: $log: exit 0"; status=1; }
        for f in "$@"; do
            grep -qF -- "$f" "$log" || { echo "FAIL: $log lacks \"$f\""; status=1; }
        done
        echo "$log: exit $rc, names: $*"
    }
    cp $props props.orig
    sed -i '/^escapePatches/d' $props
    rc=0; thermalDEMFoam > log.noEscape 2>&1 || rc=$?
    check log.noEscape $rc "particles are outside the mesh" "escapePatches (<patch>);" "was written"
    cp props.orig $props
    sed -i 's/^escapePatches .*/escapePatches   (outlett);/' $props
    rc=0; thermalDEMFoam > log.noPatch 2>&1 || rc=$?
    check log.noPatch $rc "escapePatches" "outlett" "names no patch" "outlet"
    grep -q "^Time = " log.noPatch && { echo "FAIL: log.noPatch: a step was taken"; status=1; }
    cp props.orig $props
    sed -i 's/^escapePatches .*/escapePatches   outlet;/' $props
    sed -i 's/^endTime .*/endTime         0.002;/' system/controlDict
    rc=0; thermalDEMFoam > log.oneName 2>&1 || rc=$?
    if [ $rc = 0 ] && grep -q "particles leave through patch outlet" log.oneName; then
        echo "log.oneName: one name without parentheses taken as (outlet)"
    else echo "FAIL: log.oneName: escapePatches outlet; not taken (exit $rc)"; status=1; fi
    rm -rf 0.00[0-9]*
    cp props.orig $props
    sed -i 's/^escapePatches .*/escapePatches   (inlet);/' $props
    rc=0; thermalDEMFoam > log.wall 2>&1 || rc=$?
    check log.wall $rc "escapePatches: patch inlet is also a DEM wall"
    [ $status = 0 ] && echo PASS
    exit $status ;;
esac
