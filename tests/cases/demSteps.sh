#!/usr/bin/env bash
# Steps chosen for the user, on the heatingBed case (settling bed, contacts, convection) for
# 0.01 s. Each variant (1) logs the CFD and DEM steps it chose and the limit that bound each,
# as expected, and (2) except courant, equals bit for bit the same run with those steps given
# by hand (demDeltaT <step>, adjustTimeStep no, deltaT <step>): every field and particle file
# of the last time, written with 17 digits.
#   demSteps.sh <variant> <workdir>
#   auto            demDeltaT auto, deltaT 1 ms: n = the fewest DEM steps within the limit
#   subSteps        demSubSteps 400, deltaT 1 ms: DEM step 2.5 us
#   adjust          demDeltaT 2.5e-6, adjustTimeStep yes, maxDeltaT 1.2345 ms: 493 DEM steps
#   adjustSubSteps  demSubSteps 200, adjustTimeStep yes, maxDeltaT 2 ms: 200 x the limit binds
#   courant         demDeltaT 2.5e-6, adjustTimeStep yes, maxCo 0.002: the Courant step
#                   binds and varies, each step a whole number of DEM steps (no hand run)
#   autoParallel    auto on 2 ranks (split in x): the ranks agree on one limit (the smallest)
#                   and both runs' processor files are compared
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
variant=$1; work=$2
parallel=no
[ "$variant" = autoParallel ] && { parallel=yes; variant=auto; }
source "$here/../../etc/bashrc"
rm -rf "$work"; mkdir -p "$work"
props=constant/thermalDEMProperties
prep() {  # prep <dir>
    cp -r "$here/heatingBed" "$1"
    (cd "$1"
     foamDictionary -entry endTime -set 0.01 system/controlDict > /dev/null
     foamDictionary -entry writeControl -set runTime system/controlDict > /dev/null
     foamDictionary -entry writeInterval -set 0.005 system/controlDict > /dev/null
     foamDictionary -entry writePrecision -set 17 system/controlDict > /dev/null
     blockMesh > log.blockMesh 2>&1
     if [ $parallel = yes ]; then
         cp "$here/parallelBed/system/decomposeParDict" system/
         decomposePar > log.decomposePar 2>&1
     fi)
}
set_() { foamDictionary -entry "$2" -set "$3" "$1" > /dev/null; }
add_() { foamDictionary -entry "$2" -add "$3" "$1" > /dev/null; }
solve() {
    if [ $parallel = yes ]; then (cd "$1" && mpirun -np 2 thermalDEMFoam -parallel \
        > log.thermalDEMFoam 2>&1) || { tail -30 "$1/log.thermalDEMFoam"; exit 1; }
    else (cd "$1" && thermalDEMFoam > log.thermalDEMFoam 2>&1) \
        || { tail -30 "$1/log.thermalDEMFoam"; exit 1; }
    fi
}

prep "$work/chosen"
cd "$work/chosen"
case $variant in
auto)           set_ $props demDeltaT auto ;;
subSteps)       foamDictionary -entry demDeltaT -remove $props > /dev/null
                add_ $props demSubSteps 400 ;;
adjust)         set_ $props demDeltaT 2.5e-6
                set_ system/controlDict adjustTimeStep yes
                add_ system/controlDict maxCo 0.5
                add_ system/controlDict maxDeltaT 1.2345e-3
                set_ system/controlDict deltaT 1.2345e-3 ;;
adjustSubSteps) foamDictionary -entry demDeltaT -remove $props > /dev/null
                add_ $props demSubSteps 200
                set_ system/controlDict adjustTimeStep yes
                add_ system/controlDict maxCo 0.5
                add_ system/controlDict maxDeltaT 2e-3
                set_ system/controlDict deltaT 2e-3 ;;
courant)        set_ $props demDeltaT 2.5e-6
                set_ system/controlDict adjustTimeStep yes
                add_ system/controlDict maxCo 0.002
                add_ system/controlDict maxDeltaT 1 ;;
*) echo "unknown variant $variant"; exit 2 ;;
esac
cd - > /dev/null
solve "$work/chosen"

# the choice as logged, checked; prints "<cfd step> <dem step>" for the hand run
steps=$(python3 - "$variant" "$work/chosen/log.thermalDEMFoam" <<'PY'
import re, sys
variant, log = sys.argv[1], open(sys.argv[2]).read()
lines = re.findall(r"thermalDEM: steps: CFD (\S+) s \(bound: (\w+)\), (\d+) x DEM (\S+) s "
                   r"\(bound: (\w+)\)", log)
lim = re.search(r"mechanical limit on dt\s+(\S+) s", log)
if not lines or not lim:
    sys.exit("FAIL: no steps line or no stability report in the log")
limit = float(lim.group(1))          # printed to 4 digits
fail = []
for cfd, cb, n, dem, db in lines:
    cfd, n, dem = float(cfd), int(n), float(dem)
    if abs(n * dem - cfd) > 1e-12 * cfd:
        fail.append(f"CFD step {cfd!r} is not {n} x DEM step {dem!r}")
    if dem > limit * (1 + 1e-3):
        fail.append(f"DEM step {dem!r} above the advisor's limit {limit}")
# exact: the library warns of any DEM step above its limit (the report prints 4 digits)
if "Warning: dt" in log:
    fail.append("a DEM step above the advisor's limit: " + log[log.index("Warning: dt"):][:120])
cfd, cb, n, dem, db = lines[0]
cfd, n, dem = float(cfd), int(n), float(dem)
expect = {"auto": ("deltaT", "contact"), "subSteps": ("deltaT", "demSubSteps"),
          "adjust": ("maxDeltaT", "demDeltaT"), "adjustSubSteps": ("contact", "demSubSteps"),
          "courant": ("Courant", "demDeltaT")}[variant]
if (cb, db) != expect:
    fail.append(f"bounds ({cb}, {db}), expected {expect}")
if variant == "auto":
    # the fewest DEM steps within the limit: one fewer would exceed it
    if not (n == round(1e-3 / dem) and 1e-3 / (n - 1) > limit * (1 - 1e-3)):
        fail.append(f"{n} DEM steps of {dem!r} is not the fewest within {limit}")
if variant == "subSteps" and (n, dem) != (400, 1e-3 / 400):
    fail.append(f"{n} x {dem!r}, expected 400 x {1e-3 / 400!r}")
if variant == "adjust" and (n, cfd) != (493, 493 * 2.5e-6):
    fail.append(f"{n} x DEM = {cfd!r}, expected 493 x 2.5e-6 (maxDeltaT rounded down)")
if variant == "adjustSubSteps" and not (n == 200 and abs(dem / limit - 1) < 1e-3):
    fail.append(f"{n} x {dem!r}, expected 200 x the limit {limit}")
if variant == "courant":
    if len(set(l[0] for l in lines)) < 2:
        fail.append("the Courant step did not change")
    if any(l[1] != "Courant" for l in lines):
        fail.append("a step not bound by Courant: " + str([l[1] for l in lines]))
for f in fail:
    print("FAIL:", f, file=sys.stderr)
print(f"{len(lines)} choices logged, first: CFD {cfd!r} s ({cb}), {n} x DEM {dem!r} s ({db})",
      file=sys.stderr)
if fail:
    sys.exit(1)
print(repr(cfd), repr(dem))
PY
)
echo "chosen: CFD and DEM steps $steps"
if [ "$variant" = courant ]; then echo "PASS: $variant"; exit 0; fi

read -r cfd dem <<< "$steps"
prep "$work/byHand"
# by sed: foamDictionary -set would round the values to 6 digits
(cd "$work/byHand" && sed -i "s/^demDeltaT .*/demDeltaT       $dem;/" $props \
    && sed -i "s/^deltaT .*/deltaT          $cfd;/" system/controlDict)
solve "$work/byHand"
dirs=.; [ $parallel = yes ] && dirs="processor0 processor1"
last=$(cd "$work/chosen/${dirs%% *}" && ls -d [0-9]* | sort -g | tail -1)
[ "$last" != 0 ] || { echo "FAIL: nothing written"; exit 1; }
status=0; n=0
for d in $dirs; do
for f in U p T alpha dragSource lagrangian/thermalDEMCloud/{positions,U,omega,T,f,torque,Q,contactKind,contactOther,contactTri,contactShear,contactRoll,contactVn0}; do
    a="$work/chosen/$d/$last/$f"; b="$work/byHand/$d/$last/$f"
    [ -f "$a" ] || continue
    [ -f "$b" ] || { echo "FAIL: $d/$last/$f missing in the hand run"; status=1; continue; }
    if cmp -s <(sed 1,/^}/d "$a") <(sed 1,/^}/d "$b"); then n=$((n+1)); else
        echo "FAIL: $d/$last/$f differs from the hand run"; status=1
        diff <(sed 1,/^}/d "$a") <(sed 1,/^}/d "$b") | head -4
    fi
done
done
[ $n -ge 10 ] || { echo "FAIL: only $n files compared"; status=1; }
[ $status = 0 ] && echo "PASS: $variant: $n files at $last identical to the hand run"
exit $status
