#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer run: builds the library, the unit tests and the
# solver with -fsanitize=address,undefined into build-sanitize/ (build/ is not touched), runs
# every unit-test executable and three short solver cases, and reports any sanitizer finding.
#   tests/sanitize.sh [-j N]        (40 min on 2 shared cores, nearly all the build; use nice)
# Exit status 0 only if every unit test and case passed with no sanitizer report.
set -uo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
jobs=2
[ "${1:-}" = -j ] && jobs=$2
build=$root/build-sanitize
work=$build/cases
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g -O1"
start=$SECONDS

echo "sanitize: configuring and building in $build"
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    > "$build/cmake.log" 2>&1 || { tail -30 "$build/cmake.log"; exit 1; }
cmake --build "$build" -j "$jobs" > "$build/build.log" 2>&1 \
    || { grep -m20 -B2 -A6 "error" "$build/build.log"; exit 1; }
echo "sanitize: built in $((SECONDS - start)) s"

# OpenFOAM's own allocations live until exit: leaks are not reported. Any other finding
# stops the program with a non-zero status and its stack.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export THERMALDEM_BUILD=$build
source "$root/etc/bashrc"
report() { grep -l -E "ERROR: AddressSanitizer|runtime error:" "$@" 2>/dev/null; }
failed=()

echo "sanitize: unit tests"
mkdir -p "$build/unit"
for t in $(find "$build/tests" -maxdepth 2 -type f -name 'test_*' -executable | sort); do
    log=$build/unit/$(basename "$t").log
    if "$t" > "$log" 2>&1 && ! report "$log" > /dev/null; then
        echo "  ok    $(basename "$t") ($(grep -m1 -o '[0-9]* tests* from [0-9]* test suites* ran' "$log"))"
    else
        echo "  FAIL  $(basename "$t"): $log"; failed+=("$(basename "$t")")
    fi
done

# the three cases: heatingBed 0 -> 0.004 s (written at 0.002 s: the cloud writer) and its
# restart to 0.006 s (the restart reader, contact histories); fillAndSettle's random fill for
# 0.002 s; a library error in the run (badInput libraryErrorInRun: the stop path, state written)
runCase() {     # runCase <name> <dir>: thermalDEMFoam in <dir>, its log checked
    local name=$1 dir=$2
    if (cd "$dir" && thermalDEMFoam > "log.$name" 2>&1) && ! report "$dir/log.$name" > /dev/null
    then echo "  ok    $name"
    else echo "  FAIL  $name: $dir/log.$name"; tail -25 "$dir/log.$name"; failed+=("$name"); fi
}
echo "sanitize: cases (in $work)"
rm -rf "$work"; mkdir -p "$work"
cp -r "$root/tests/cases/heatingBed" "$work/heatingBed"
( cd "$work/heatingBed" && blockMesh > log.blockMesh 2>&1 &&
  sed -i 's/^endTime .*/endTime         0.004;/; s/^writeInterval .*/writeInterval   0.002;/' \
      system/controlDict )
runCase heatingBed "$work/heatingBed"
sed -i 's/^endTime .*/endTime         0.006;/' "$work/heatingBed/system/controlDict"
runCase heatingBedRestart "$work/heatingBed"
cp -r "$root/tests/cases/fillAndSettle" "$work/fillAndSettle"
( cd "$work/fillAndSettle" && blockMesh > log.blockMesh 2>&1 &&
  sed -i 's/^endTime .*/endTime         0.002;/; s/^writeInterval .*/writeInterval   0.002;/' \
      system/controlDict )
runCase fillAndSettle "$work/fillAndSettle"
if "$root/tests/cases/badInput.sh" libraryErrorInRun "$work/libraryErrorInRun" > "$work/libraryErrorInRun.log" 2>&1 \
    && ! report "$work/libraryErrorInRun/log.thermalDEMFoam" > /dev/null
then echo "  ok    libraryErrorInRun (stopped with its message, state written)"
else echo "  FAIL  libraryErrorInRun: $work/libraryErrorInRun.log"; failed+=(libraryErrorInRun); fi

echo "sanitize: $((SECONDS - start)) s in all"
if [ ${#failed[@]} = 0 ]; then
    echo "sanitize: clean (ASan + UBSan: unit tests and cases)"
else
    echo "sanitize: FAILED: ${failed[*]}"; exit 1
fi
