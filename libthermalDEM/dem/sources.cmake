list(APPEND THERMALDEM_SOURCES
    dem/conduction.cpp
    dem/contact.cpp
    dem/hertz.cpp
    dem/material.cpp
    dem/neighbour.cpp
    dem/particles.cpp
    dem/stability.cpp
    dem/system.cpp
    dem/history.cpp
    dem/walls.cpp
)
# The contact loops call sqrt on values that are never negative; without errno handling the
# compiler emits a bare sqrt instruction instead of a checked libm call.
# -fopenmp-simd: honour "#pragma omp simd" on the batched contact loop (no OpenMP runtime).
set_source_files_properties(dem/system.cpp dem/neighbour.cpp PROPERTIES
    COMPILE_OPTIONS "-fno-math-errno;-fopenmp-simd")
