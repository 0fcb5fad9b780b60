#!/usr/bin/env bash
# Install the "library" component of the build tree into a temporary prefix, then configure,
# build and run tests/install/consumer against it with find_package(thermalDEM).
#   installAndConsume.sh <build dir> <consumer source dir> <work dir>
set -euo pipefail
build=$1 consumer=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" --component library
test -f "$work/prefix/include/thermalDEM/dem/hertz.hpp"
test -f "$work/prefix/lib/cmake/thermalDEM/thermalDEMConfig.cmake" \
    || test -f "$work/prefix/lib64/cmake/thermalDEM/thermalDEMConfig.cmake"
cmake -S "$consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
    -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/consumer" > "$work/build.log"
"$work/consumer/consumer"
