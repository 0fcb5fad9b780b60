# libthermalDEM: plain C++17, no OpenFOAM. Each folder lists its own sources.
set(THERMALDEM_SOURCES "")
include(common/sources.cmake)
include(dem/sources.cmake)
include(exchange/sources.cmake)

add_library(thermalDEM STATIC ${THERMALDEM_SOURCES})
# Include folders (build and install tree, "thermalDEM/<folder>/<file>.hpp"): see
# cmake/thermalDEMInstall.cmake.
target_compile_options(thermalDEM PRIVATE -Wall -Wextra ${THERMALDEM_ARCH_FLAGS})
