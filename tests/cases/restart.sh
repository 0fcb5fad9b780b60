#!/usr/bin/env bash
# A run stopped and restarted (startFrom latestTime) equals the uninterrupted run bit for bit
# (serial): the heatingBed case (settling, contacts with history, convection, conduction)
# run 0 -> 0.1 s in one go, and 0 -> 0.05 s then 0.05 -> 0.1 s. Every particle file and every
# fluid field at 0.1 s, written with 17 digits (a double's round trip), must be identical.
#   restart.sh <workdir> [serial|parallel] [case]   (case: heatingBed, or binaryFill: two
#   kinds of particle with size distributions)
# parallel: the same decomposed on 2 ranks (split in x; particles cross the processor patch
# as they settle), the restart read from the processor directories; every processor's files
# compared. Then the 0.05 s state gathered by reconstructPar restarts serially with all of
# its contact histories.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work=$1
mode=${2:-serial}
case=${3:-heatingBed}
source "$here/../../etc/bashrc"
rm -rf "$work"; mkdir -p "$work"
prep() {
    cp -r "$here/$case" "$1"
    sed -i 's/^writeInterval .*/writeInterval   0.05;/; s/^writePrecision .*/writePrecision  17;/' \
        "$1/system/controlDict"
    (cd "$1" && blockMesh > log.blockMesh 2>&1)
    if [ "$mode" = parallel ]; then
        cp "$here/parallelBed/system/decomposeParDict" "$1/system/"
        (cd "$1" && decomposePar > log.decomposePar 2>&1)
    fi
}
solve() {  # solve <log>
    if [ "$mode" = parallel ]; then mpirun -np 2 thermalDEMFoam -parallel > "$1" 2>&1
    else thermalDEMFoam > "$1" 2>&1; fi
}
prep "$work/straight"
(cd "$work/straight" && solve log.thermalDEMFoam)
prep "$work/restarted"
(cd "$work/restarted" && sed -i 's/^endTime .*/endTime         0.05;/' system/controlDict \
    && solve log.first \
    && sed -i 's/^endTime .*/endTime         0.1;/' system/controlDict \
    && solve log.second)
grep "thermalDEM: restor\|thermalDEM: restart" "$work/restarted/log.second" || true
if grep -q "does not continue bit for bit" "$work/restarted/log.second"; then
    echo "FAIL: the restart from 17 digits warns that it is not exact"; exit 1
fi
dirs=.; [ "$mode" = parallel ] && dirs="processor0 processor1"
status=0; n=0
for d in $dirs; do
for f in U p T alpha dragSource lagrangian/thermalDEMCloud/{position,U,omega,T,d,kind,id,f,torque,Q,contactKind,contactOther,contactTri,contactShear,contactRoll,contactVn0}; do
    a="$work/straight/$d/0.1/$f"; b="$work/restarted/$d/0.1/$f"
    [ -f "$a" ] || { echo "FAIL: $a was not written"; status=1; continue; }
    if cmp -s <(sed 1,/^}/d "$a") <(sed 1,/^}/d "$b"); then n=$((n+1)); else
        echo "FAIL: $d/0.1/$f differs after the restart"; status=1
        diff <(sed 1,/^}/d "$a") <(sed 1,/^}/d "$b") | head -4
    fi
done
done
if [ "$mode" = parallel ]; then
    moved=$(grep "changed rank" "$work/straight/log.thermalDEMFoam" | tail -1 \
        | sed 's/.*(\([0-9]*\) since.*/\1/')
    echo "particles that changed rank in the uninterrupted run: ${moved:-0}"
fi
touching=0
for d in $dirs; do
    h="$work/straight/$d/0.05/lagrangian/thermalDEMCloud/contactKind"
    [ -f "$h" ] && touching=$((touching + $(python3 -c "import sys, foamio
print(sum(len(l) for l in foamio.read_list_of_lists(sys.argv[1])))" "$h")))
done
echo "$n files identical; $touching touching contacts carried over the restart"
[ "${touching:-0}" -gt 0 ] || { echo "FAIL: no contact history to carry (test is vacuous)"; status=1; }
if [ "$mode" = parallel ]; then
    # reconstructPar carries the contact histories: a serial restart from the gathered 0.05 s
    # restores every one of them
    g="$work/gathered"
    cp -r "$work/straight" "$g"
    (cd "$g" && reconstructPar -time 0.05 > log.reconstructPar 2>&1 && rm -rf processor* 0.1 \
        && sed -i 's/^endTime .*/endTime         0.051;/' system/controlDict \
        && thermalDEMFoam > log.serial 2>&1) || { tail -20 "$g"/log.*; status=1; }
    line=$(grep "thermalDEM: restored forces" "$g/log.serial" || true)
    echo "serial restart from the reconstructed state: ${line:-no restore line}"
    [[ "$line" == *" $touching of $touching contact histories"* ]] \
        || { echo "FAIL: expected all $touching contact histories restored"; status=1; }
fi
[ $status = 0 ] && echo "PASS: restarted run equals the uninterrupted run bit for bit"
exit $status
