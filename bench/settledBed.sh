#!/bin/sh
# settledBed benchmark: build (if needed) and run thermalDEM and, if installed, LIGGGHTS on the
# same scene and number of steps. Usage: bench/settledBed.sh [--steps N] [--particles N] ...
# Environment: BUILD_DIR (default: build next to the sources).
set -e
here=$(cd "$(dirname "$0")" && pwd)
src=$(dirname "$here")
build=${BUILD_DIR:-$src/build}
if [ ! -x "$build/bench/settledBed" ]; then
    cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$build" --target settledBed -j2
fi
exec "$build/bench/settledBed" --data "$here/settledBed/data" "$@"
