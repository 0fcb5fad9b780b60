list(APPEND THERMALDEM_SOURCES
    dem/conduction.cpp
    dem/collectiveResponse.cpp
    dem/contact.cpp
    dem/contactHistory.cpp
    dem/energyLedger.cpp
    dem/hertz.cpp
    dem/inputValidation.cpp
    dem/integrator.cpp
    dem/material.cpp
    dem/neighbour.cpp
    dem/pairContacts.cpp
    dem/pairTable.cpp
    dem/particleTransfer.cpp
    dem/particles.cpp
    dem/releaseCheck.cpp
    dem/sizeDistribution.cpp
    dem/stability.cpp
    dem/system.cpp
    dem/wallContacts.cpp
    dem/walls.cpp
)
# The contact loops call sqrt on values that are never negative; without errno handling the
# compiler emits a bare sqrt instruction instead of a checked libm call.
# -fopenmp-simd: honour "#pragma omp simd" on the batched contact loop (no OpenMP runtime).
# -mprefer-vector-width=256: the contact loop is gather-bound; 4-wide gathers measured ~10 %
# faster than 8-wide ones on the AMD EPYC (Zen 4) development machine. Harmless elsewhere.
include(CheckCXXCompilerFlag)
set(THERMALDEM_DEM_FAST_OPTIONS -fno-math-errno -fopenmp-simd)
check_cxx_compiler_flag(-mprefer-vector-width=256 THERMALDEM_HAS_PREFER_VECTOR_WIDTH)
if(THERMALDEM_HAS_PREFER_VECTOR_WIDTH)
    list(APPEND THERMALDEM_DEM_FAST_OPTIONS -mprefer-vector-width=256)
endif()
set_source_files_properties(dem/pairContacts.cpp dem/wallContacts.cpp dem/integrator.cpp
    dem/system.cpp dem/neighbour.cpp PROPERTIES
    COMPILE_OPTIONS "${THERMALDEM_DEM_FAST_OPTIONS}")
