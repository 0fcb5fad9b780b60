list(APPEND THERMALDEM_SOURCES
    exchange/inputChecks.cpp
    exchange/drag.cpp
    exchange/particleForces.cpp
    exchange/convection.cpp
    exchange/particleHeat.cpp
    exchange/wallConvection.cpp
    exchange/equilibrium.cpp
    exchange/sphereGeometry.cpp
    exchange/revVoidFraction.cpp
    exchange/particleVoidFraction.cpp
    exchange/cellVoidFraction.cpp
)
