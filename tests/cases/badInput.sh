#!/usr/bin/env bash
# Bad input stops cleanly with a message that names what is wrong: each variant spoils one
# thing of the heatingBed case and requires (1) a non-zero exit, (2) every listed piece of
# text in the log (file, keyword, value, what would be valid), (3) for errors met after the
# run has advanced, the state at that time written (nothing lost).
#   badInput.sh <variant> <workdir>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
variant=$1; work=$2
source "$here/../../etc/bashrc"
rm -rf "$work"; cp -r "$here/heatingBed" "$work"; cd "$work"
props=constant/thermalDEMProperties
written=""          # a time folder that must exist afterwards
case $variant in
misspeltKeyword)
    sed -i 's/^demDeltaT /demDeltT /' $props
    expect=("demDeltaT" "thermalDEMProperties") ;;
unknownDragModel)
    sed -i 's/^dragModel       BrownLawler;/dragModel       brownLawler;/' $props
    expect=("Unknown dragModel brownLawler" "(BrownLawler DiFelice Gidaspow WenYu)" "thermalDEMProperties") ;;
unknownDragCoefficient)
    sed -i 's/^dragModel       BrownLawler;/dragModel       BrownLawler;\nBrownLawlerCoeffs { chi 4.75; n 3; }/' $props
    expect=("Unknown coefficient n in BrownLawlerCoeffs" "Valid BrownLawlerCoeffs coefficients are: (chi)" "thermalDEMProperties") ;;
unusedModelCoeffs)
    # coefficients of a model that is not selected would be silently ignored
    sed -i 's/^dragModel       BrownLawler;/dragModel       BrownLawler;\nDiFeliceCoeffs { chi 3.7; }/' $props
    expect=("DiFeliceCoeffs is given but dragModel is BrownLawler" "thermalDEMProperties") ;;
unknownParticleVoidFraction)
    sed -i 's/^cellVoidFraction centre;/cellVoidFraction centre;\nparticleVoidFraction rev;/' $props
    expect=("Unknown particleVoidFraction rev" "(REV cell)" "thermalDEMProperties") ;;
badRestitution)
    sed -i 's/ e 0.9;/ e 1.5;/' $props
    expect=("aluminium" "1.5" "thermalDEMProperties") ;;
demStepAboveLimit)
    sed -i 's/^demDeltaT       5e-6;/demDeltaT       5e-5;/; s/^deltaT          1e-3;/deltaT          1e-3;/' $props
    expect=("dt = 5e-05 is not valid" "contact time" "remedies" "thermalDEMProperties") ;;
bothDEMStepKeywords)
    sed -i 's/^demDeltaT       5e-6;/demDeltaT       5e-6;\ndemSubSteps     200;/' $props
    expect=("both demDeltaT and demSubSteps given" "demDeltaT auto" "thermalDEMProperties") ;;
subStepsAboveLimit)
    # 2 sub-steps of the 1 ms CFD step: 0.5 ms, far above the contact limit
    sed -i 's/^demDeltaT       5e-6;/demSubSteps     2;/' $props
    expect=("DEM step 0.0005" "is refused" "contact time" "demSubSteps") ;;
couplingStepAboveLimit)
    # the earlier coupling (the fluid's response frozen over the CFD step) with a 20 ms step:
    # above its limit -(m/beta) ln(1 - 2 alpha^2), 8.05 ms for the densest cell at the start
    # (alpha 0.476, m/beta 13.3 ms): refused before the first step
    sed -i 's/^dragModel       BrownLawler;/dragModel       BrownLawler;\ncollectiveResponse no;/' $props
    sed -i 's/^deltaT          1e-3;/deltaT          2e-2;/; s/^writeInterval .*/writeInterval   0.1;/' system/controlDict
    expect=("exceeds the coupling limit" "0.00805" "collectiveResponse yes" "allowUnstableCoupling" "Nothing was written" "thermalDEMProperties") ;;
cfdStepNotMultiple)
    sed -i 's/^deltaT          1e-3;/deltaT          1.0001e-3;/' system/controlDict
    expect=("not a whole multiple of demDeltaT" "0.0010001" "controlDict deltaT") ;;
particleOutsideMesh)
    # one more particle, above the column's top
    python3 - <<'PY'
f = 'constant/particlePositions'
s = open(f).read().replace('\n294\n(', '\n295\n(').rstrip()
assert s.endswith(')')
open(f, 'w').write(s[:-1] + '(0.006 0.006 0.07)\n)\n')
PY
    expect=("1 particles are outside the mesh" "first ids: 294") ;;
missingWallEntry)
    sed -i 's/^    walls { material aluminium; rigid yes; thermal adiabatic; }$//' $props
    expect=("wall patch walls has no entry in walls" "thermalDEMProperties") ;;
porosityBelowFloor)
    # the bed compacts as it settles: a floor between the densest cell's start (0.476) and
    # its settled value
    sed -i 's/^alphaMin        0.3;/alphaMin        0.47;/' $props
    expect=("is below alphaMin 0.47" "was written")
    written=any ;;
*) echo "unknown variant $variant"; exit 2 ;;
esac
blockMesh > log.blockMesh 2>&1
if thermalDEMFoam > log.thermalDEMFoam 2>&1; then
    echo "FAIL: $variant: the run did not stop"; exit 1
fi
status=0
for e in "${expect[@]}"; do
    if ! grep -qF -- "$e" log.thermalDEMFoam; then
        echo "FAIL: $variant: message lacks '$e'"; status=1
    fi
done
if [ -n "$written" ]; then
    last=$(ls -d [0-9]* | sort -g | tail -1)
    if [ "$last" = 0 ] || [ ! -f "$last/lagrangian/thermalDEMCloud/positions" ]; then
        echo "FAIL: $variant: nothing was written when the run stopped"; status=1
    else
        echo "state at t = $last was written"
    fi
fi
grep -B1 -A6 "FATAL" log.thermalDEMFoam | head -12
[ $status = 0 ] && echo "PASS: $variant stopped with a clear message"
exit $status
