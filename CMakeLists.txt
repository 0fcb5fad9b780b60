# thermalDEMFoam: the DEM library, its tests and benchmarks (CMake), and the OpenFOAM solver
# (built from its Make/files and Make/options, see cmake/foamApplication.cmake).
cmake_minimum_required(VERSION 3.18)
project(thermalDEMFoam VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# -march=native goes on the library, tests and benchmarks, not on the OpenFOAM solver, whose
# inlined templates must round exactly as Debian's generic x86-64 libraries do.
option(THERMALDEM_NATIVE "Tune libthermalDEM for this machine's CPU (-march=native)" ON)
set(THERMALDEM_ARCH_FLAGS "")
if(THERMALDEM_NATIVE)
    set(THERMALDEM_ARCH_FLAGS -march=native)
endif()
option(THERMALDEM_SOLVER "Build the OpenFOAM solver (needs FOAM_SRC)" ON)

add_subdirectory(libthermalDEM)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
add_subdirectory(tutorials/stabilityMap)

if(THERMALDEM_SOLVER)
    include(cmake/foamApplication.cmake)
    add_subdirectory(solvers)
endif()
include(cmake/thermalDEMInstall.cmake)
