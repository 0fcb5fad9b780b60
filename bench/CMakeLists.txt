# Benchmarks: print figures, assert nothing.

# settledBed: 20,000 settled spheres, Hertz + history + conduction, 5 walls (see README.md).
add_executable(settledBed settledBed/main.cpp)
target_link_libraries(settledBed PRIVATE thermalDEM)
target_compile_definitions(settledBed PRIVATE
    THERMALDEM_BENCH_DATA="${CMAKE_CURRENT_SOURCE_DIR}/settledBed/data")
