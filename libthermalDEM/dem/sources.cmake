list(APPEND THERMALDEM_SOURCES
    dem/hertz.cpp
)
