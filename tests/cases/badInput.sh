#!/usr/bin/env bash
# Bad input stops cleanly with a message that names what is wrong: each variant spoils one
# thing of the heatingBed case and requires (1) a non-zero exit, (2) every listed piece of
# text in the log (file, keyword, value, what would be valid), (3) for errors met after the
# run has advanced, the state at that time written (nothing lost). Restart variants first
# run the case to t = 0.002 (written), then spoil the written state and continue.
#   badInput.sh <variant> <workdir>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
variant=$1; work=$2
source "$here/../../etc/bashrc"
rm -rf "$work"; cp -r "$here/heatingBed" "$work"; cd "$work"
props=constant/thermalDEMProperties
written=""          # a time folder that must exist afterwards
reject=()           # text that must not be in the log (a stream's name for the file's)
warnOnly=""         # set: the input is warned about, the run goes on and ends with status 0
log=log.thermalDEMFoam
inRun=""            # set: the error is met during the run (a parallel variant may step first)
tp=constant/transportProperties
cloud=0.002/lagrangian/thermalDEMCloud
np=1                # ranks (a parallel variant decomposes the case in x, as parallelBed)
solve() {
    if [ $np = 1 ]; then thermalDEMFoam
    else timeout 300 mpirun -np $np thermalDEMFoam -parallel; fi
}
# run 0 -> 0.002 s, written, and set the continuation to 0.004 s
prerun() {
    sed -i 's/^endTime .*/endTime         0.002;/; s/^writeInterval .*/writeInterval   0.002;/' \
        system/controlDict
    blockMesh > log.blockMesh 2>&1
    if [ $np != 1 ]; then
        cp "$here/parallelBed/system/decomposeParDict" system/
        decomposePar > log.decomposePar 2>&1
    fi
    solve > log.prerun 2>&1 || { tail -20 log.prerun; echo "FAIL: prerun"; exit 1; }
    [ $np != 1 ] || [ -f $cloud/T ] || { echo "FAIL: prerun wrote no cloud"; exit 1; }
    sed -i 's/^endTime .*/endTime         0.004;/' system/controlDict
}
# drop the last entry of a written list (one entry short), "N(...)" or uniform "N{...}"
shorten() {
    python3 - "$1" <<'PY2'
import re, sys
f = sys.argv[1]
s = open(f).read()
m = re.search(r'\n(\d+)\{', s)
if m:
    s = s[:m.start()] + '\n%d{' % (int(m.group(1)) - 1) + s[m.end():]
else:
    m = re.search(r'\n(\d+)\n\(\n', s)
    lines = s[m.end():].split('\n')
    s = s[:m.start()] + '\n%d\n(\n' % (int(m.group(1)) - 1) + '\n'.join(lines[1:])
open(f, 'w').write(s)
PY2
}
# the one-kind particles {} made the kind <name> of particles { <name> { ... } <more> }
asKind() {
    python3 - "$props" "$1" "${2:-}" <<'PY2'
import sys
f, name, more = sys.argv[1:4]
s = open(f).read()
a = s.index('particles\n{'); b = s.index('}', a)
body = s[s.index('{', a) + 1:b]
s = (s[:a] + 'particles\n{\n    %s\n    {' % name + body + '    }\n'
     + ('    %s\n' % more if more else '') + '}' + s[b + 1:])
open(f, 'w').write(s)
PY2
}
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
particleOutsideMeshParallel)
    # the same on 2 ranks: the streamed read names the particle no rank holds
    np=2
    python3 - <<'PY2'
f = 'constant/particlePositions'
s = open(f).read().replace('\n294\n(', '\n295\n(').rstrip()
open(f, 'w').write(s[:-1] + '(0.006 0.006 0.07)\n)\n')
PY2
    expect=("294 of the 295 particles" "1 in no rank's cells (outside the mesh?), first ids: 294") ;;
missingWallEntry)
    sed -i 's/^    walls { material aluminium; rigid yes; thermal adiabatic; }$//' $props
    expect=("wall patch walls has no entry in walls" "thermalDEMProperties") ;;
porosityBelowFloor)
    # the bed compacts as it settles: a floor between the densest cell's start (0.476) and
    # its settled value
    sed -i 's/^alphaMin        0.3;/alphaMin        0.47;/' $props
    expect=("is below alphaMin 0.47" "was written")
    written=any ;;
particleDiameterZero)
    sed -i 's/^    d             0.0015;/    d             0;/' $props
    expect=("particles d 0 is not valid" "> 0 [m]" "thermalDEMProperties") ;;
materialDensityZero)
    sed -i 's/ rho 2700;/ rho 0;/' $props
    expect=("material aluminium" "rho = 0 is not valid" "thermalDEMProperties") ;;
materialCpZero)
    sed -i 's/ Cp 900;/ Cp 0;/' $props
    expect=("material aluminium" "cp = 0 is not valid" "thermalDEMProperties") ;;
dragChiNegative)
    sed -i 's/^dragModel       BrownLawler;/dragModel       BrownLawler;\nBrownLawlerCoeffs { chi -4.75; }/' $props
    expect=("chi = -4.75 is not valid" ">= 0" "thermalDEMProperties") ;;
revRadiusZero)
    sed -i 's/^cellVoidFraction centre;/cellVoidFraction centre;\nparticleVoidFraction REV;\nREVCoeffs { radius 0; }/' $props
    expect=("REVradius = 0 is not valid" "> 0" "thermalDEMProperties") ;;
fluidCpZero)
    sed -i 's/^Cp .*/Cp      0;/' $tp
    expect=("Cp 0 is not valid" "> 0 [J/(kg K)]" "transportProperties") ;;
fluidNuNegative)
    sed -i 's/^nu .*/nu      -1e-6;/' $tp
    expect=("nu -1e-06 is not valid" "> 0 [m2/s]" "transportProperties") ;;
fluidRhoNegative)
    sed -i 's/^rho .*/rho     -1000;/' $tp
    expect=("rho -1000 is not valid" "> 0 [kg/m3]" "transportProperties") ;;
fluidKappaZero)
    sed -i 's/^kappa .*/kappa   0;/' $tp
    expect=("kappa 0 is not valid" "> 0 [W/(m K)]" "transportProperties") ;;
fluidKappaNegative)
    sed -i 's/^kappa .*/kappa   -0.6;/' $tp
    expect=("kappa -0.6 is not valid" "> 0 [W/(m K)]" "transportProperties") ;;
misspeltOptionalKeyword)
    sed -i 's/^dragModel       BrownLawler;/dragModel       BrownLawler;\ncollectiveRespnse no;/' $props
    expect=("Unknown keyword collectiveRespnse in thermalDEMProperties" "did you mean collectiveResponse?" "thermalDEMProperties") ;;
misspeltConduction)
    sed -i 's/^conduction      yes;/conductoin      no;/' $props
    expect=("Unknown keyword conductoin in thermalDEMProperties" "did you mean conduction?" "thermalDEMProperties") ;;
misspeltAlphaMin)
    sed -i 's/^alphaMin        0.3;/alphaMn         0.3;/' $props
    expect=("Unknown keyword alphaMn in thermalDEMProperties" "did you mean alphaMin?" "thermalDEMProperties") ;;
misspeltMaterialKeyword)
    sed -i 's/ lambda 237;/ lamda 237;/' $props
    expect=("Unknown keyword lamda in thermalDEMProperties.materials.aluminium" "did you mean lambda?" "Valid keywords of materials.<name>") ;;
misspeltParticlesKeyword)
    sed -i 's/^    T             298.15;/    T             298.15;\n    frozn         yes;/' $props
    expect=("Unknown keyword frozn in thermalDEMProperties.particles" "did you mean frozen?" "thermalDEMProperties") ;;
misspeltFillKeyword)
    sed -i 's/^    positionsFile particlePositions;/    fill { min (0 0 0); max (0.012 0.012 0.03); number 10; seeed 2; }/' $props
    expect=("Unknown keyword seeed in thermalDEMProperties.particles.fill" "did you mean seed?" "thermalDEMProperties") ;;
misspeltWallKeyword)
    sed -i 's/^    walls { material aluminium; rigid yes;/    walls { material aluminium; rigd yes;/' $props
    expect=("Unknown keyword rigd in thermalDEMProperties.walls.walls" "did you mean rigid?" "thermalDEMProperties") ;;
emptyProperties)
    : > $props
    expect=("constant/thermalDEMProperties exists but is not a dictionary" "remove it to solve the fluid alone") ;;
headerlessProperties)
    sed -i '/^FoamFile/,/^}/d' $props
    expect=("constant/thermalDEMProperties exists but is not a dictionary" "FoamFile header") ;;
wallEntryNoPatch)
    sed -i 's/^    inlet { material/    inlte { material/' $props
    expect=("walls entry inlte names no patch" "did you mean inlet?" "thermalDEMProperties") ;;
fillNumberNegative)
    sed -i 's/^    positionsFile particlePositions;/    fill { min (0 0 0); max (0.012 0.012 0.03); number -5; }/' $props
    expect=("fill number -5 is not valid" ">= 1" "thermalDEMProperties") ;;
emptyPositions)
    python3 -c "
f = 'constant/particlePositions'; s = open(f).read()
open(f, 'w').write(s[:s.index('\n294\n(')] + '\n0()\n')"
    expect=("holds no particle" "positionsFile particlePositions" "thermalDEMProperties") ;;
particleTemperatureZero)
    sed -i 's/^    T             298.15;/    T             0;/' $props
    expect=("particles T 0 is not valid" "> 0 [K]" "thermalDEMProperties") ;;
wallTemperatureNegative)
    sed -i 's/^    walls { material aluminium; rigid yes; thermal adiabatic; }/    walls { material aluminium; rigid yes; thermal fixedTemperature; T -5; }/' $props
    expect=("wall walls: T -5 is not valid" "> 0 [K]" "thermalDEMProperties") ;;
inletTemperatureNegative)
    sed -i 's/value uniform 353.15;/value uniform -353.15;/' 0/T
    expect=("patch inlet holds T -353.15" "> 0 [K]" "0/T") ;;
alphaAtStart)
    sed 's/object .*/object alpha;/; s/^internalField .*/internalField uniform 1;/' 0/T > 0/alpha
    expect=("0/alpha is present, but there is no cloud at t = 0" "Remove 0/alpha") ;;
initialOverlap)
    # one more particle 1.44 mm from the first (d 1.5 mm: overlap 0.08 of the radius)
    python3 - <<'PY2'
import re
f = 'constant/particlePositions'
s = open(f).read()
m = re.search(r'\n294\n\(\n\(([^)]*)\)', s)
x = [float(v) for v in m.group(1).split()]
s = s.replace('\n294\n(', '\n295\n(').rstrip()
open(f, 'w').write(s[:-1] + '(%.9g %.9g %.9g)\n)\n' % (x[0] + 1.44e-3, x[1], x[2]))
PY2
    expect=("initial overlap / smaller radius = 0.08" "maxInitialOverlap = 0.05" "thermalDEMProperties") ;;
fillTooDense)
    # a million 1.5 mm spheres in 4.3 cm3: a solid fraction of 409, refused at once
    sed -i 's/^    positionsFile particlePositions;/    fill { min (0 0 0); max (0.012 0.012 0.03); number 1000000; }/' $props
    expect=("fill number 1000000 of d 0.0015" "solid fraction of 409" "cannot exceed 0.3841" "thermalDEMProperties") ;;
diameterInMillimetres)
    sed -i 's/^    d             0.0015;/    d             1.5;/' $props
    expect=("particles d 1.5 [m] is larger than the mesh" "d 0.0015 for 1.5 mm" "thermalDEMProperties") ;;
libraryErrorInRun)
    # a library error in the DEM sub-steps of the step to 0.003 s (faultTest.H): the run
    # stops with its message and writes the state it reached
    export THERMALDEM_FAULT_AT=0.0025
    expect=("the library stopped the step to t = 0.003" "THERMALDEM_FAULT_AT = 0.0025 is not valid"
            "The state at t = 0.003 was written")
    written=any ;;
particleInsideTriangleWall)
    # one more particle, 87 % of its radius inside the side wall x = 0 (a triangle wall;
    # once accepted and shot off at 0.69 m/s)
    python3 - <<'PY2'
f = 'constant/particlePositions'
s = open(f).read().replace('\n294\n(', '\n295\n(').rstrip()
open(f, 'w').write(s[:-1] + '(9.75e-05 0.006 0.05)\n)\n')
PY2
    expect=("particle 294 and wall walls (triangle" "initial overlap / radius = 0.87"
            "maxInitialOverlap = 0.05" "thermalDEMProperties") ;;
particleTemperatureAbsurd)
    # once a floating-point exception in the fluid's linear solver
    sed -i 's/^    T             298.15;/    T             1e300;/' $props
    expect=("particles T 1e+300 is not valid" "at most 5000 K" "melting" "thermalDEMProperties") ;;
inletTemperatureAbsurd)
    sed -i 's/value uniform 353.15;/value uniform 1e300;/' 0/T
    expect=("patch inlet holds T 1e+300" "at most 5000 K" "0/T") ;;
wallTemperatureAbsurd)
    sed -i 's/^    walls { material aluminium; rigid yes; thermal adiabatic; }/    walls { material aluminium; rigid yes; thermal fixedTemperature; T 1e300; }/' $props
    expect=("wall walls: T 1e+300 is not valid" "at most 5000 K" "thermalDEMProperties") ;;
courantAboveMaxCo)
    # the fluid alone at a 2 s step: Courant 3.33 at the inlet cells (0.5 sum |phi| dt / V),
    # above maxCo 1 (the default): warned about, not refused
    rm $props
    sed -i 's/^deltaT .*/deltaT          2;/; s/^endTime .*/endTime         2;/; s/^writeInterval .*/writeInterval   2;/' system/controlDict
    warnOnly=yes
    expect=("the Courant number of the first step is 3.33" "above maxCo 1" "deltaT 2 s"
            "adjustTimeStep yes with maxCo") ;;
diskFull)
    # the disk fills while t = 0.002 is written: the case on a tmpfs 100 kB larger than the
    # meshed case (a write takes about 220 kB), the log outside it; needs root (mount),
    # skipped (status 77) where mounting is not permitted
    sed -i 's/^endTime .*/endTime         0.002;/; s/^writeInterval .*/writeInterval   0.002;/' \
        system/controlDict
    blockMesh > log.blockMesh 2>&1
    need=$(du -sk 0 constant system | awk '{s += $1} END {print s}')
    mkdir full
    if ! mount -t tmpfs -o size=$((need + 100))k tmpfs full 2> log.mount; then
        echo "SKIP: diskFull: mount -t tmpfs not permitted ($(cat log.mount))"; exit 77
    fi
    trap 'cd "$work"; umount "$work/full"' EXIT
    cp -r 0 constant system full/; cd full
    log=$work/log.thermalDEMFoam
    expect=("failed: no space left on the device holding" "No space left on device"
            "restart from the last complete time") ;;
libraryErrorInRunParallel)
    # the same on 2 ranks: one rank cannot write while the other waits in an exchange, so
    # every rank stops at once (no hang) and the message names the last written time
    np=2; inRun=yes
    export THERMALDEM_FAULT_AT=0.0025
    expect=("the library stopped the step to t = 0.003 on rank"
            "THERMALDEM_FAULT_AT = 0.0025 is not valid" "the last written time holds the state") ;;
restartTEmpty)
    prerun
    python3 -c "
import re; f = '$cloud/T'; s = open(f).read()
m = re.search(r'\n\d+\n\(\n', s); e = s.index(')', m.end())
open(f, 'w').write(s[:m.start()] + '\n0()\n' + s[e + 1:])"
    expect=("T holds 0 entries but the positions hold 294 particles" "$cloud") ;;
restartTShort)
    prerun; shorten $cloud/T
    expect=("T holds 293 entries but the positions hold 294 particles" "$cloud") ;;
restartIdShort)
    prerun; shorten $cloud/id
    expect=("id holds 293 entries but the positions hold 294 particles" "$cloud") ;;
restartOmegaShort)
    prerun; shorten $cloud/omega
    expect=("omega holds 293 entries but the positions hold 294 particles" "$cloud") ;;
restartQShort)
    prerun; shorten $cloud/Q
    expect=("Q holds 293 entries but the positions hold 294 particles" "$cloud") ;;
restartWithoutCloud)
    prerun; rm -r 0.002/lagrangian
    expect=("the cloud thermalDEMCloud was written with 294 particles but 0 were read" "not re-created from constant/") ;;
restartWithoutCloudOrMarker)
    prerun; rm -r 0.002/lagrangian 0.002/uniform/thermalDEMCloud
    expect=("restart at t = 0.002 has no cloud" "not re-created from constant/") ;;
restartOtherKinds)
    # written with the one kind "particles"; restarted with the same particles as kind "bed"
    prerun
    asKind bed
    expect=("was written with the particle kinds" "(particles)" "(bed)" "Keep the kinds' names and order") ;;
restartWithoutExactPositions)
    prerun; rm $cloud/position
    expect=("position (the exact centres) is missing" "$cloud") ;;
restartWithoutPositions)
    # OpenFOAM's own cloud files (positions, coordinates) deleted, the exact centres kept
    prerun; rm -f $cloud/positions $cloud/coordinates
    expect=("position holds 294 entries but the positions hold 0 particles"
            "no particle was read from" "positions: is that file missing?") ;;
restartWithoutContactHistory)
    prerun; rm $cloud/contactShear
    expect=("contactShear" "$cloud") ;;
restartUnfinishedWrite)
    # killed while writing: the cloud's marker (written last) and its last files missing
    prerun; rm 0.002/uniform/thermalDEMCloud $cloud/contact*
    expect=("has no \"0.002/uniform/thermalDEMCloud\", which is written last" "did not finish" "Restart from the time before (0") ;;
restartAlphaOutOfRange)
    # the fluid fraction the last step wrote, replaced by values above 1
    prerun
    python3 -c "
import re; f = '0.002/alpha'; s = open(f).read()
s, n = re.subn(r'internalField\s+nonuniform[^;]*;', 'internalField   uniform 1.5;', s)
assert n == 1; open(f, 'w').write(s)"
    expect=("0.002/alpha holds alpha 1.5 in cell 0" "expected a fluid fraction in (0, 1]") ;;
restartOneRankAlphaMissing)
    # 2 ranks, processor1's alpha deleted: every rank stops, naming the rank
    np=2; prerun; rm processor1/0.002/alpha
    expect=("alpha is missing on rank(s) 1(1) but present on the others") ;;
subDictionaryErrorParallel)
    # on 2 ranks an error in a sub-dictionary names the file, not the stream it came through
    np=2
    sed -i 's/^    T             298.15;/    T             0;/' $props
    expect=("particles T 0 is not valid" "thermalDEMProperties")
    reject=("IOstream") ;;
restartOneRankCloudMissing)
    # 2 ranks, processor0's cloud deleted: every rank must stop (no hang, no particle lost)
    np=2; prerun; rm -r processor0/$cloud
    [ -f processor1/$cloud/position ] || { echo "FAIL: processor1 holds no cloud (vacuous)"; exit 1; }
    expect=("was written with 294 particles but" "per rank: 2(0 " "not re-created from constant/") ;;
injectionUnknownKind|injectionUnknownPatch|injectionWallPatch|injectionRateZero|\
injectionEndBeforeStart|injectionMissingRate|injectionUnknownType|injectionMisspeltKeyword)
    # injection {} at the top level: one bad entry each (the one kind is named "particles")
    entry="type patch; kind particles; patch outlet; rate 1000;"
    case $variant in
    injectionUnknownKind) entry="type patch; kind feed; patch outlet; rate 1000;"
        expect=("injection feed kind feed is not a kind of particles {}" "Valid kinds: 1(particles)") ;;
    injectionUnknownPatch) entry="type patch; kind particles; patch outlett; rate 1000;"
        expect=("injection feed patch outlett is no patch of the mesh" "Valid: the open patches of the mesh that are not DEM walls 1(outlet)") ;;
    injectionWallPatch) entry="type patch; kind particles; patch inlet; rate 1000;"
        expect=("injection feed patch inlet is a DEM wall (walls {})" "1(outlet)") ;;
    injectionRateZero) entry="type patch; kind particles; patch outlet; rate 0;"
        expect=("injection feed rate 0 is not valid; expected a finite number of particles per second > 0 [1/s]") ;;
    injectionEndBeforeStart) entry="$entry start 0.01; end 0.005;"
        expect=("injection feed end 0.005 is not valid; expected a finite time >= start 0.01 [s]") ;;
    injectionMissingRate) entry="type patch; kind particles; patch outlet;"
        expect=("rate" "not found" "injection.feed") ;;
    injectionUnknownType) entry="type cone; kind particles;"
        expect=("injection feed type cone is not valid; expected one of (positions patch)") ;;
    injectionMisspeltKeyword) entry="$entry strat 0.01;"
        expect=("Unknown keyword strat" "did you mean start?") ;;
    esac
    printf 'injection\n{\n    feed { %s }\n}\n' "$entry" >> $props
    expect+=("thermalDEMProperties") ;;
injectionTimeBeforeStart|injectionPointOutsideMesh)
    # a positions injection: its time before the start time; a centre above the column
    time=0.001; z=0.03
    [ $variant = injectionTimeBeforeStart ] && time=-0.001
    [ $variant = injectionPointOutsideMesh ] && z=0.07
    printf 'FoamFile { version 2.0; format ascii; class vectorField; object batch; }\n2\n((0.006 0.006 0.02) (0.006 0.006 %s))\n' $z > constant/batch
    printf 'injection\n{\n    batch { type positions; kind particles; positionsFile batch; time %s; }\n}\n' $time >> $props
    if [ $variant = injectionTimeBeforeStart ]; then
        expect=("injection batch time -0.001 is before the start time 0" "Expected a time >= 0")
    else
        expect=("injection batch positionsFile batch: entry 1, centre (0.006 0.006 0.07)" "is outside the mesh")
    fi
    expect+=("thermalDEMProperties") ;;
injectionAfterEnd)
    # a stream that starts after endTime (0.1 s): valid for a later run, so warned only
    printf 'injection\n{\n    feed { type patch; kind particles; patch outlet; rate 1000; start 0.5; }\n}\n' >> $props
    warnOnly=yes
    expect=("injection feed start 0.5 is too late to enter by endTime 0.1 (system/controlDict); nothing enters in this run"
            "thermalDEMProperties") ;;
duplicateMaterial)
    # the same name twice: OpenFOAM would merge the two (the later E wins), silently
    sed -i 's/^    aluminium { E 6.9e7;\(.*\)$/    aluminium { E 6.9e7;\1\n    aluminium { E 2e6;\1/' $props
    [ "$(grep -c '^    aluminium {' $props)" = 2 ] || { echo "FAIL: no second material (vacuous)"; exit 1; }
    expect=("duplicate entry: aluminium" "thermalDEMProperties") ;;
duplicateMaterialParallel)
    np=2
    sed -i 's/^    aluminium { E 6.9e7;\(.*\)$/    aluminium { E 6.9e7;\1\n    aluminium { E 2e6;\1/' $props
    expect=("duplicate entry: aluminium" "thermalDEMProperties") ;;
injectionIntoFrozenBed)
    # a frozen bed with an injection: the injected particles would hang where they enter
    python3 - $props <<'PY2'
import sys
f = sys.argv[1]
s = open(f).read()
s = s.replace('particles\n{\n', 'particles\n{\n    frozen yes;\n', 1)
open(f, 'w').write(s + 'injection\n{\n    feed { type patch; kind particles; patch outlet; rate 1000; }\n}\n')
PY2
    expect=("injection is given but particles {} has frozen yes" "set frozen no" "thermalDEMProperties") ;;
particleTemperatureCelsius)
    # 80 (C meant) for the particles' T: valid in kelvin (a cryogenic bed), so warned only
    sed -i 's/^    T             298.15;$/    T             80;/' $props
    grep -q "^    T             80;" $props || { echo "FAIL: T not changed (vacuous)"; exit 1; }
    warnOnly=yes
    expect=("particles T 80 K is below 200 K: temperatures are in kelvin (80 C would be 353.15 K)"
            "thermalDEMProperties") ;;
fillAndPositionsFile)
    # one kind with both a fill and a positions file: one of them would be ignored
    sed -i 's/^    positionsFile particlePositions;$/&\n    fill { min (0 0 0); max (0.01 0.01 0.01); number 5; }/' $props
    grep -q "fill {" $props || { echo "FAIL: no fill added (vacuous)"; exit 1; }
    expect=("particles particles has both fill and positionsFile (positionsFile particlePositions)"
            "expected one of them" "thermalDEMProperties") ;;
tableWithNormalCoeffs)
    # the coefficients of a law not chosen beside sizeDistribution table: they would be ignored
    sed -i 's/^    d             0.0015;$/    sizeDistribution table; tableCoeffs { points ((0.0014 0) (0.0016 1)); }\n    normalCoeffs { mean 0.0015; sd 1e-4; min 0.0014; max 0.0016; }/' $props
    grep -q "normalCoeffs" $props || { echo "FAIL: no normalCoeffs added (vacuous)"; exit 1; }
    expect=("normalCoeffs is given but sizeDistribution is table" "its coefficients would be ignored"
            "thermalDEMProperties") ;;
restartAddedKindWithFill)
    # a kind added at a restart (after the written one) with a fill of its own: the fill
    # would not be placed
    prerun
    asKind particles "extra { material aluminium; d 0.0015; T 298.15; fill { min (0 0 0); max (0.01 0.01 0.01); number 5; } }"
    expect=("particles extra fill: the kind is new at the restart from t = 0.002"
            "(particles)" "enters by injection only" "thermalDEMProperties") ;;
kindWithoutPositions)
    # a kind with neither fill nor positionsFile that no injection names
    sed -i 's/^    positionsFile particlePositions;$//' $props
    expect=("particles particles has neither fill nor positionsFile, and no entry of injection {} names it" "thermalDEMProperties") ;;
*) echo "unknown variant $variant"; exit 2 ;;
esac
[ -f constant/polyMesh/faces ] || blockMesh > log.blockMesh 2>&1
if [ $np != 1 ] && [ ! -d processor0 ]; then
    cp "$here/parallelBed/system/decomposeParDict" system/
    decomposePar > log.decomposePar 2>&1
fi
if solve > "$log" 2>&1; then
    [ -n "$warnOnly" ] || { echo "FAIL: $variant: the run did not stop"; exit 1; }
elif [ -n "$warnOnly" ]; then
    tail -20 "$log"; echo "FAIL: $variant: a warning only, but the run stopped"; exit 1
fi
if [ $np != 1 ] && [ -z "$inRun" ] && grep -q "^Time = " "$log"; then
    echo "FAIL: $variant: the run stepped before stopping"; exit 1
fi
status=0
for e in "${expect[@]}"; do
    if ! grep -qF -- "$e" "$log"; then
        echo "FAIL: $variant: message lacks '$e'"; status=1
    fi
done
for e in "${reject[@]}"; do
    if grep -qF -- "$e" "$log"; then
        echo "FAIL: $variant: message holds '$e'"; status=1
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
grep -B1 -A6 "FATAL" "$log" | head -12 || true
grep -A4 "^--> FOAM Warning" "$log" | head -8 || true
[ $status = 0 ] && echo "PASS: $variant $([ -n "$warnOnly" ] && echo warned || echo stopped) with a clear message"
exit $status
