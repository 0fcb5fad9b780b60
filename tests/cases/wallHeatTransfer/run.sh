#!/usr/bin/env bash
# Case-level test of the wallNusseltTemperature boundary condition (fluid-to-wall convection,
# Nu_w = a Re_D^b Pr^c): a lumped air slab between two walls cools as
#     T(t) = Twall + (T0 - Twall) exp(-h_w A t/(rho Cp V));   check.py says what is compared.
#   run.sh <workdir>
# Runs, in <workdir>:
#   given/  the case as it is (Uref 0.1 m/s in the dictionary)            -> check.py
#   field/  the same without Uref: the velocity is taken from the field
#           (|mean alpha U| = the plug flow's 0.1 m/s)                    -> check.py --reference given
#   b042/   the same with the alternative exponent b 0.42 (h_w 0.53 times as large): the
#           dictionary's exponent is the one applied                      -> check.py
#   noB/, badD/  bad input: no exponent b, D -0.01: the solver must stop with a FatalIOError
#           naming the keyword (and the value)
set -euo pipefail
work=$1
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../../../etc/bashrc"
rm -rf "$work"; mkdir -p "$work"
status=0

setup() {  # setup <name>: a fresh copy of the case, meshed
    cp -r "$here" "$work/$1"
    rm -f "$work/$1/run.sh" "$work/$1/check.py"
    (cd "$work/$1" && blockMesh > log.blockMesh 2>&1)
}

setup given
(cd "$work/given" && thermalDEMFoam > log.thermalDEMFoam 2>&1)
python3 "$here/check.py" "$work/given" || status=1

setup field
sed -i '/^ *Uref  *0.1;/d' "$work/field/0/T"
! grep -q 'Uref ' <(sed 's|//.*||' "$work/field/0/T") || { echo "FAIL: Uref not removed"; exit 1; }
(cd "$work/field" && thermalDEMFoam > log.thermalDEMFoam 2>&1)
python3 "$here/check.py" "$work/field" --reference "$work/given" || status=1

setup b042
sed -i 's/^\( *\)b  *0.53;/\1b       0.42;/' "$work/b042/0/T"
grep -q '^ *b  *0.42;' "$work/b042/0/T" || { echo "FAIL: b not changed"; exit 1; }
(cd "$work/b042" && thermalDEMFoam > log.thermalDEMFoam 2>&1)
python3 "$here/check.py" "$work/b042" || status=1

badInput() {  # badInput <name> <sed script for 0/T> <expected message (grep -F)>
    setup "$1"
    sed -i "$2" "$work/$1/0/T"
    if (cd "$work/$1" && thermalDEMFoam > log.thermalDEMFoam 2>&1); then
        echo "FAIL: $1: the solver ran on bad input"; status=1; return
    fi
    if grep -q 'FOAM FATAL IO ERROR' "$work/$1/log.thermalDEMFoam" \
        && grep -qF "$3" "$work/$1/log.thermalDEMFoam"; then
        echo "bad input $1: FatalIOError: $(grep -F "$3" "$work/$1/log.thermalDEMFoam" | head -1)"
    else
        echo "FAIL: $1: no FatalIOError with '$3'; log ends:"; tail -15 "$work/$1/log.thermalDEMFoam"
        status=1
    fi
}
badInput noB '/^ *b  *0.53;/d' 'keyword b (the exponent of Re_D'
badInput badD 's/^\( *\)b  *0.53;/\1b       0.53;\n\1D       -0.01;/' 'D -0.01 is not valid'

if [ $status -eq 0 ]; then echo "PASS: wallHeatTransfer"; else echo "FAIL: wallHeatTransfer"; fi
exit $status
