#!/bin/sh
# settledBed benchmark: build (if needed) and run thermalDEM, LIGGGHTS and LAMMPS on the same
# scene and number of steps. The peers are Debian's packages liggghts and lammps (program lmp),
# installed here when missing and wanted (needs root or password-less sudo; else they are
# skipped with a message). Usage: bench/settledBed.sh [--steps N] [--sizes A:B] [--no-lammps] ...
# (bench/README.md). Environment: BUILD_DIR (default: build next to the sources).
set -e
here=$(cd "$(dirname "$0")" && pwd)
src=$(dirname "$here")
build=${BUILD_DIR:-$src/build}

# install <program> <package>: apt-get install, after apt-get update if the first try fails
install() {
    command -v "$1" >/dev/null 2>&1 && return 0
    sudo=""
    if [ "$(id -u)" != 0 ]; then
        command -v sudo >/dev/null 2>&1 || { echo "$1 missing and no sudo: not installed"; return 0; }
        sudo="sudo -n"
    fi
    echo "$1 missing: apt-get install -y $2"
    export DEBIAN_FRONTEND=noninteractive
    $sudo apt-get install -y -qq "$2" >/dev/null 2>&1 ||
        { $sudo apt-get update -qq && $sudo apt-get install -y -qq "$2" >/dev/null; } ||
        echo "$2 could not be installed: $1 skipped"
}
case " $* " in *" --no-liggghts "*) ;; *) install liggghts liggghts ;; esac
case " $* " in *" --no-lammps "*) ;; *) install lmp lammps ;; esac

if [ ! -x "$build/bench/settledBed" ]; then
    cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$build" --target settledBed -j2
fi
exec "$build/bench/settledBed" --data "$here/settledBed/data" "$@"
