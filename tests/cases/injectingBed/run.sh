#!/usr/bin/env bash
# injectingBed: particles enter during the run (a batch from a positions file at t = 0.02 s,
# a stream at the inlet patch, 2950 per second) and leave through the open ends
# (escapePatches); the checks of check.py. Modes:
#   serial     one rank, 0 -> 0.2 s
#   parallel   the same on 2 ranks split in x (parallelBed's decomposeParDict: the inlet is
#              split between them), then check.py, and the particles that entered against a
#              serial run's: injected.dat's entries to 0.04 s identical (time, id, kind, d,
#              centre, T; 17 digits)
#   restart    0 -> 0.1 s in one go against 0 -> 0.05 s and a restart to 0.1 s, with the
#              stream running across the restart and a candidate deferred at 0.05 s: every
#              cloud file and the cloud's marker (the injection's state) identical at 0.1 s
#   restartParallel   the same on 2 ranks, each processor's files
#   restartEmptyAuto  restart, from an empty start (the bed's fill removed: only injected
#              particles) with demDeltaT auto and the impact speed estimated
#              (maxImpactSpeed 0): the estimate of the start, kept over the restart, gives
#              the same DEM step (estimated again from the particles at 0.05 s it was 5 %
#              shorter, and the restart not exact)
#   restartAutoParallel  restartParallel with demDeltaT auto and maxImpactSpeed 0 (the fill
#              kept): each rank keeps its own estimate (each assessed its own particles)
#   run.sh <workdir> serial|parallel|restart|restartParallel|restartEmptyAuto|restartAutoParallel
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work=$1; mode=$2
source "$here/../../../etc/bashrc"
rm -rf "$work"; mkdir -p "$(dirname "$work")"
cp -r "$here" "$work"
cd "$work"
blockMesh > log.blockMesh 2>&1 || { tail -20 log.blockMesh; exit 1; }
decompose() {
    cp "$here/../parallelBed/system/decomposeParDict" system/
    decomposePar > log.decomposePar 2>&1 || { tail -20 log.decomposePar; exit 1; }
}
solve() {  # solve <np> <log>
    if [ "$1" = 1 ]; then thermalDEMFoam > "$2" 2>&1 || { tail -30 "$2"; exit 1; }
    else mpirun -np "$1" thermalDEMFoam -parallel > "$2" 2>&1 || { tail -30 "$2"; exit 1; }; fi
}
if [ $mode = restartEmptyAuto ] || [ $mode = restartAutoParallel ]; then
    p=constant/thermalDEMProperties
    sed -i 's/^demDeltaT .*/demDeltaT       auto;/; s/^maxImpactSpeed .*/maxImpactSpeed  0;/' $p
    if [ $mode = restartEmptyAuto ]; then
        sed -i '/^        fill { min (0 0 0.012)/d' $p
        grep -q "fill {" $p && { echo "FAIL: the bed's fill is still there (vacuous)"; exit 1; }
        mode=restart
    else
        mode=restartParallel
    fi
fi
case $mode in
serial)
    solve 1 log.thermalDEMFoam
    python3 "$here/check.py" . log.thermalDEMFoam ;;
parallel)
    serial=../injectingBed.serialReference.$$
    cp -r . $serial
    (cd $serial && solve 1 log.thermalDEMFoam)
    decompose
    solve 2 log.thermalDEMFoam
    status=0
    python3 "$here/check.py" . log.thermalDEMFoam parallel || status=1
    # the entries of the first 0.04 s (40 steps, the batch and the crowded start of the
    # stream); later the beds of the two runs part (the fluid's solvers converge to their
    # tolerance, which differs between 1 and 2 ranks, and the collisions amplify it: at 0.1 s
    # the centres differ by 3e-5 m (median), and a candidate that grazes a particle is
    # placed in one run and deferred in the other (here from 0.085 s on)
    a=$serial/postProcessing/injection/0/injected.dat b=postProcessing/injection/0/injected.dat
    early() { awk '!/^#/ && $1 <= 0.0400001' "$1"; }
    n=$(early $b | wc -l)
    if cmp -s <(early $a) <(early $b) && [ "$n" -gt 100 ]; then
        echo "injected.dat to 0.04 s identical on 1 and 2 ranks: $n particles (time, id, kind, d, centre, T)"
    else
        echo "FAIL: the particles that entered by 0.04 s differ between 1 and 2 ranks ($n):"
        diff <(early $a) <(early $b) | head -6; status=1
    fi
    first=$(diff <(grep -v '^#' $a) <(grep -v '^#' $b) | sed -n '2s/^< \([^ ]*\).*/\1/p')
    echo "the whole files: $(cmp -s $a $b && echo identical || echo "first difference at t = $first s")"
    rm -rf $serial
    [ $status = 0 ] && echo PASS
    exit $status ;;
restart|restartParallel)
    sed -i 's/^writeInterval .*/writeInterval   0.05;/; s/^writePrecision .*/writePrecision  17;/;
            s/^endTime .*/endTime         0.1;/' system/controlDict
    np=1; dirs=.
    if [ $mode = restartParallel ]; then np=2; dirs="processor0 processor1"; decompose; fi
    r=../restarted.$$
    cp -r . $r
    solve $np log.thermalDEMFoam
    (cd $r && sed -i 's/^endTime .*/endTime         0.05;/' system/controlDict && solve $np log.first \
        && sed -i 's/^endTime .*/endTime         0.1;/' system/controlDict && solve $np log.second)
    status=0; n=0
    for p in $dirs; do
        for f in $(cd $p/0.1/lagrangian/thermalDEMCloud && ls) ../../uniform/thermalDEMCloud; do
            a=$p/0.1/lagrangian/thermalDEMCloud/$f b=$r/$p/0.1/lagrangian/thermalDEMCloud/$f
            if cmp -s <(sed 1,/^}/d $a) <(sed 1,/^}/d $b); then n=$((n+1))
            else echo "FAIL: $a differs after the restart"; status=1; fi
        done
    done
    marker=$r/0.05/uniform/thermalDEMCloud
    [ $np = 1 ] || marker=$r/processor0/0.05/uniform/thermalDEMCloud
    deferred=$(sed -n 's/^ *deferredSource *\([0-9]*\).*/\1/p' $marker)
    echo "$n cloud files (and markers) identical at 0.1 s; $deferred candidate(s) deferred at the restart at 0.05 s"
    [ "${deferred:-0}" -gt 0 ] || { echo "FAIL: none deferred at the restart (vacuous)"; status=1; }
    grep -q "injected in the step to t = 0.051 " $r/log.second \
        || { echo "FAIL: the stream did not run on after the restart"; status=1; }
    if grep -q "^maxImpactSpeed  0;" constant/thermalDEMProperties; then
        grep -q "the impact speed of the run that wrote t = 0.05, kept" $r/log.second \
            || { echo "FAIL: the restart did not keep the start's impact speed"; status=1; }
        a=$(grep "thermalDEM: steps:" log.thermalDEMFoam | head -1)
        b=$(grep "thermalDEM: steps:" $r/log.second | head -1)
        echo "DEM steps: uninterrupted '$a', restarted '$b'"
        [ "$a" = "$b" ] || { echo "FAIL: the restart chose another DEM step"; status=1; }
    fi
    rm -rf $r
    [ $status = 0 ] && echo "PASS: bit for bit across the restart"
    exit $status ;;
esac
