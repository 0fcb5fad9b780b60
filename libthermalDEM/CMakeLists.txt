# libthermalDEM: plain C++17, no OpenFOAM. Each folder lists its own sources.
set(THERMALDEM_SOURCES "")
include(common/sources.cmake)
include(dem/sources.cmake)
include(exchange/sources.cmake)

add_library(thermalDEM STATIC ${THERMALDEM_SOURCES})
target_include_directories(thermalDEM PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(thermalDEM PRIVATE -Wall -Wextra ${THERMALDEM_ARCH_FLAGS})
if(TARGET Eigen3::Eigen)
    target_link_libraries(thermalDEM PUBLIC Eigen3::Eigen)
endif()
