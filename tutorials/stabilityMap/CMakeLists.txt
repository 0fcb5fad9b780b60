# stabilityMap tutorial program. Built from the top-level project (add_subdirectory line in
# its CMakeLists.txt) or on its own: cmake -S tutorials/stabilityMap -B <dir>, which then
# builds libthermalDEM itself.
if(NOT TARGET thermalDEM)
    cmake_minimum_required(VERSION 3.18)
    project(stabilityMap LANGUAGES CXX)
    set(CMAKE_CXX_STANDARD 17)
    set(CMAKE_CXX_STANDARD_REQUIRED ON)
    if(NOT CMAKE_BUILD_TYPE)
        set(CMAKE_BUILD_TYPE Release)
    endif()
    set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
    set(THERMALDEM_ARCH_FLAGS "")
    get_filename_component(THERMALDEM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
    add_subdirectory(${THERMALDEM_ROOT}/libthermalDEM ${CMAKE_CURRENT_BINARY_DIR}/libthermalDEM)
endif()

# experiments.hpp (beside this file) is shared with tests/stability, which includes it from here.
add_executable(stabilityMap stabilityMap.cpp)
target_link_libraries(stabilityMap PRIVATE thermalDEM)
