#!/usr/bin/env bash
# Stage-1 check of the coupled solver's fluid side: with no particles, thermalDEMFoam must
# solve exactly what pimpleFoam solves. Runs the cavity case with both, serial or decomposed
# on 2 ranks, and requires every linear-solver line (initial and final residuals to 17 digits,
# iteration counts) and every continuity-error line to be identical.
# kEpsilon: the same, serial, with the k-epsilon model (cavityKEpsilon overlay): the
# phase-averaged turbulence of thermalDEMFoam must reduce to pimpleFoam's at alpha = 1.
#   pimpleEquivalence.sh serial|parallel|kEpsilon <workdir>
set -euo pipefail
mode=$1; work=$2
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../../etc/bashrc"
rm -rf "$work"; mkdir -p "$work"
run() {  # run <solver> <dir>
    local solver=$1 dir=$2
    cp -r "$here/../../tutorials/cavity" "$dir"; rm -f "$dir/Allrun" "$dir/README.md"
    [ "$mode" = kEpsilon ] && cp -r "$here/cavityKEpsilon/0" "$here/cavityKEpsilon/constant" "$dir/"
    (cd "$dir" && blockMesh > log.blockMesh 2>&1
     if [ "$mode" = parallel ]; then
         decomposePar > log.decomposePar 2>&1
         mpirun -np 2 "$solver" -parallel > "log.$solver" 2>&1
     else
         "$solver" > "log.$solver" 2>&1
     fi)
    grep -E '^(DIC|DILU|smooth|GAMG|PCG|PBiCG|PBiCGStab|[A-Za-z]+): *Solving for|time step continuity' \
        "$dir/log.$solver" > "$dir/residuals" || true
}
run pimpleFoam "$work/pimpleFoam"
run thermalDEMFoam "$work/thermalDEMFoam"
n=$(wc -l < "$work/pimpleFoam/residuals")
steps=$(grep -c '^Time = ' "$work/pimpleFoam/log.pimpleFoam" || true)
echo "pimpleFoam: $steps time steps, $n solver and continuity lines ($mode)"
# 20 steps x 2 outer x (2 U components + 2 p correctors + 2 continuity) = 240 lines
[ "$steps" -eq 20 ] || { echo "FAIL: pimpleFoam ran $steps of 20 steps"; exit 1; }
[ "$n" -ge 200 ] || { echo "FAIL: only $n residual lines parsed"; exit 1; }
if diff -q "$work/pimpleFoam/residuals" "$work/thermalDEMFoam/residuals" >/dev/null; then
    echo "PASS: thermalDEMFoam's $n residual lines equal pimpleFoam's"
else
    echo "FAIL: residual histories differ:"; diff "$work/pimpleFoam/residuals" "$work/thermalDEMFoam/residuals" | head -20
    exit 1
fi
