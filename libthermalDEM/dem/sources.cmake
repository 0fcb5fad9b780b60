list(APPEND THERMALDEM_SOURCES
    dem/conduction.cpp
    dem/contact.cpp
    dem/hertz.cpp
    dem/material.cpp
    dem/neighbour.cpp
    dem/particles.cpp
    dem/stability.cpp
    dem/system.cpp
    dem/walls.cpp
)
