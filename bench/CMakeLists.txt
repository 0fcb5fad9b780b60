# Benchmarks: print figures, assert nothing.

# settledBed: 20,000 settled spheres, Hertz + history + conduction, 5 walls (see README.md);
# polydisperse beds of the same box are settled once and cached in settledBedCache/.
add_executable(settledBed settledBed/main.cpp settledBed/scene.cpp settledBed/bed.cpp
               settledBed/peers.cpp)
target_link_libraries(settledBed PRIVATE thermalDEM)
target_compile_definitions(settledBed PRIVATE
    THERMALDEM_BENCH_DATA="${CMAKE_CURRENT_SOURCE_DIR}/settledBed/data"
    THERMALDEM_BENCH_CACHE="${CMAKE_CURRENT_BINARY_DIR}/settledBedCache")
