#!/usr/bin/env bash
# A run stopped and restarted (startFrom latestTime) equals the uninterrupted run bit for bit
# (serial): the heatingBed case (settling, contacts with history, convection, conduction)
# run 0 -> 0.1 s in one go, and 0 -> 0.05 s then 0.05 -> 0.1 s. Every particle file and every
# fluid field at 0.1 s, written with 17 digits (a double's round trip), must be identical.
#   restart.sh <workdir>
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work=$1
source "$here/../../etc/bashrc"
rm -rf "$work"; mkdir -p "$work"
prep() {
    cp -r "$here/heatingBed" "$1"
    sed -i 's/^writeInterval .*/writeInterval   0.05;/; s/^writePrecision .*/writePrecision  17;/' \
        "$1/system/controlDict"
    (cd "$1" && blockMesh > log.blockMesh 2>&1)
}
prep "$work/straight"
(cd "$work/straight" && thermalDEMFoam > log.thermalDEMFoam 2>&1)
prep "$work/restarted"
(cd "$work/restarted" && sed -i 's/^endTime .*/endTime         0.05;/' system/controlDict \
    && thermalDEMFoam > log.first 2>&1 \
    && sed -i 's/^endTime .*/endTime         0.1;/' system/controlDict \
    && thermalDEMFoam > log.second 2>&1)
grep "thermalDEM: restor\|thermalDEM: restart" "$work/restarted/log.second" || true
status=0; n=0
for f in U p T alpha dragSource lagrangian/thermalDEMCloud/{position,U,omega,T,f,torque,Q,contactHistory}; do
    a="$work/straight/0.1/$f"; b="$work/restarted/0.1/$f"
    [ -f "$a" ] || { echo "FAIL: $a was not written"; status=1; continue; }
    if cmp -s <(sed 1,/^}/d "$a") <(sed 1,/^}/d "$b"); then n=$((n+1)); else
        echo "FAIL: 0.1/$f differs after the restart"; status=1
        diff <(sed 1,/^}/d "$a") <(sed 1,/^}/d "$b") | head -4
    fi
done
touching=$(awk '/^records/ {print $2}' "$work/straight/0.05/lagrangian/thermalDEMCloud/contactHistory")
echo "$n files identical; $touching touching contacts carried over the restart"
[ "${touching:-0}" -gt 0 ] || { echo "FAIL: no contact history to carry (test is vacuous)"; status=1; }
[ $status = 0 ] && echo "PASS: restarted run equals the uninterrupted run bit for bit"
exit $status
