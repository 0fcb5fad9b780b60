# libthermalDEM: plain C++17, no OpenFOAM. Each folder lists its own sources.
set(THERMALDEM_SOURCES "")
include(common/sources.cmake)
include(dem/sources.cmake)
include(exchange/sources.cmake)

add_library(thermalDEM STATIC ${THERMALDEM_SOURCES})
# Build tree only: the install tree's include folders are set by cmake/thermalDEMInstall.cmake.
target_include_directories(thermalDEM PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_compile_options(thermalDEM PRIVATE -Wall -Wextra ${THERMALDEM_ARCH_FLAGS})
