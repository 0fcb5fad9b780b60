#!/usr/bin/env bash
# Particles decomposed with the mesh: a decomposed run must give the serial run's
# particles.
#   parallelBed.sh dem <nRanks> <workdir>   DEM-dominated bed (tests/cases/parallelBed: 294
#       spheres settling in still air on a 350 K plate, contact conduction), settled 0.05 s in
#       serial, then 1000 DEM steps (0.005 s) serial and decomposed from that state
#       (decomposePar of the serial time: a restart-style start with contact histories), on 2
#       ranks split in x or 4 ranks split 2 x 2 (diagonal ranks share an edge, no face).
#       Checks: the same particles (count and ids, exact); positions within 1e-9 d and
#       temperatures within 1e-9 of their rise (the issue's 1e-9; only the order of force and
#       heat sums differs between the runs); heat conserved in the decomposed run (particles
#       store what the plate gave, bed.dat residual below 1e-9 relative); the contact
#       histories reconstructPar gathered are the serial run's: the same
#       contacts, their states within 1e-9 of the largest (the issue's 1e-9; measured 7e-11:
#       a spring sums 1000 steps of tangential displacement).
#   parallelBed.sh heating <workdir>        heatingBed (hot water through 294 settling spheres,
#       0.1 s) on 1 and 2 ranks, with div(alphaPhi,T) Gauss upwind: the same particles; energy
#       balance closes to 1e-6 relative, as in serial. (With the case's limitedLinear the 2-rank
#       run loses 1.3e-6 J, 3.8e-6 of the first step's heat, in the cell at the processor patch
#       next to the inlet: OpenFOAM's limited face value across a processor patch is not
#       conservative there; with upwind the first step's residual is 1e-12.)
#       particle-mean temperature history within 1 % of the serial rise (the fluid's linear
#       solvers converge to their tolerance, 1e-8 for p, which differs between 1 and 2 ranks).
#   parallelBed.sh fill <workdir>           fillAndSettle on 2 ranks: the parallel fill, particles
#       migrating across the processor boundary as they fall and settle; fillAndSettle's own
#       check (all 300 inside, at rest, solid fraction) and at least one migration.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../../etc/bashrc"
mode=$1; shift
setTimes() {  # setTimes <case> <endTime> <writeInterval>
    sed -i "s/^endTime .*/endTime         $2;/; s/^writeInterval .*/writeInterval   $3;/" \
        "$1/system/controlDict"
}
decompose() {  # decompose <case> <nRanks>
    local n=$2 split="(2 1 1)"
    [ "$n" = 4 ] && split="(2 2 1)"
    sed -i "s/^numberOfSubdomains .*/numberOfSubdomains $n;/; s/n ([0-9 ]*);/n $split;/" \
        "$1/system/decomposeParDict"
}
runPar() {  # runPar <case> <nRanks> [decomposePar args]
    local dir=$1 n=$2; shift 2
    local over=""; [ "$n" -gt 2 ] && over="--oversubscribe"
    (cd "$dir" && decomposePar "$@" > log.decomposePar 2>&1 \
        && mpirun $over -np "$n" thermalDEMFoam -parallel > log.thermalDEMFoam 2>&1 \
        && reconstructPar -latestTime > log.reconstructPar 2>&1) \
        || { tail -30 "$dir"/log.*; exit 1; }
}
case $mode in
dem)
    n=$1; work=$2
    rm -rf "$work"; mkdir -p "$work"
    cp -r "$here/parallelBed" "$work/base"; rm -f "$work/base/compare.py"
    (cd "$work/base" && blockMesh > log.blockMesh 2>&1 && setTimes . 0.05 0.05 \
        && thermalDEMFoam > log.thermalDEMFoam 2>&1) || { tail -30 "$work/base/log.thermalDEMFoam"; exit 1; }
    for d in serial parallel; do cp -r "$work/base" "$work/$d"; setTimes "$work/$d" 0.055 0.005; done
    rm -rf "$work/serial/postProcessing" "$work/parallel/postProcessing"
    (cd "$work/serial" && thermalDEMFoam > log.thermalDEMFoam 2>&1) || { tail -30 "$work/serial/log.thermalDEMFoam"; exit 1; }
    decompose "$work/parallel" "$n"
    runPar "$work/parallel" "$n" -time 0.05
    # the closing lines' accounting: the refresh is a part of the communication, its waiting
    # a part of the refresh (each rank's; the maxima compared)
    python3 - "$work/parallel/log.thermalDEMFoam" <<'PY2' || exit 1
import re, sys
t = open(sys.argv[1]).read()
c = re.search(r"communication .*?: ([\d.eE+-]+) s on the slowest rank", t)
r = re.search(r"ghost refresh of every DEM sub-step: ([\d.eE+-]+) to ([\d.eE+-]+) s over the "
              r"ranks, of which waiting for the other ranks' ghosts ([\d.eE+-]+) to ([\d.eE+-]+) s", t)
if not (c and r):
    sys.exit('FAIL: no communication or ghost refresh line in the log')
comm, (rMin, rMax, wMin, wMax) = float(c.group(1)), map(float, r.groups())
print('communication %.3g s (slowest rank); refresh %.3g-%.3g s, waiting %.3g-%.3g s'
      % (comm, rMin, rMax, wMin, wMax))
if not (0 < rMin and wMax <= rMax and rMax <= comm * (1 + 1e-3) + 1e-3):
    sys.exit('FAIL: the refresh is not a part of the communication, or its waiting of it')
PY2
    grep -h "contact histories" "$work/parallel/log.thermalDEMFoam" || true
    python3 "$here/parallelBed/compare.py" "$work/serial" "$work/parallel" \
        --pos 1e-9 --T 1e-9 --heat 1e-9 --history 1e-9
    ;;
heating)
    work=$1
    rm -rf "$work"; mkdir -p "$work"
    for d in serial parallel; do
        cp -r "$here/heatingBed" "$work/$d"; rm -f "$work/$d/check.py"
        cp "$here/parallelBed/system/decomposeParDict" "$work/$d/system/"
        sed -i 's/div(alphaPhi,T) .*;/div(alphaPhi,T) Gauss upwind;/' "$work/$d/system/fvSchemes"
        (cd "$work/$d" && blockMesh > log.blockMesh 2>&1)
    done
    (cd "$work/serial" && thermalDEMFoam > log.thermalDEMFoam 2>&1) || { tail -30 "$work/serial/log.thermalDEMFoam"; exit 1; }
    decompose "$work/parallel" 2
    runPar "$work/parallel" 2
    python3 "$here/parallelBed/compare.py" "$work/serial" "$work/parallel" \
        --Tmean 0.01 --heat 1e-6
    ;;
fill)
    # fillAndSettle on 2 ranks: 300 spheres drawn by the parallel fill, falling through the
    # processor boundary and settling: particles migrate (with their histories), none is lost
    work=$1
    rm -rf "$work"; mkdir -p "$(dirname "$work")"
    cp -r "$here/fillAndSettle" "$work"
    cp "$here/parallelBed/system/decomposeParDict" "$work/system/"
    (cd "$work" && blockMesh > log.blockMesh 2>&1)
    runPar "$work" 2
    moved=$(grep -c "changed rank" "$work/log.thermalDEMFoam" || true)
    total=$(grep "changed rank" "$work/log.thermalDEMFoam" | tail -1 | sed 's/.*(\([0-9]*\) since.*/\1/')
    echo "migration: particles changed rank in $moved CFD steps, ${total:-0} in all"
    [ "${total:-0}" -gt 0 ] || { echo "FAIL: no particle changed rank (migration not exercised)"; exit 1; }
    python3 "$here/fillAndSettle/check.py" "$work"
    ;;
*) echo "usage: parallelBed.sh dem <nRanks> <workdir> | heating <workdir> | fill <workdir>"; exit 2 ;;
esac
