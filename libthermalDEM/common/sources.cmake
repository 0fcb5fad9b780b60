list(APPEND THERMALDEM_SOURCES
    common/version.cpp
)
