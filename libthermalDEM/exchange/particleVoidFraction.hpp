// How the void fraction seen by each particle is found (keyword "particleVoidFraction"):
//   cell  the void fraction of the cells the particle maps to (cellVoidFraction.hpp)
//   REV   the REV sphere around the particle (revVoidFraction.hpp), coefficient radius [m]
#pragma once

#include "thermalDEM/common/selector.hpp"

namespace thermalDEM {
namespace exchange {

enum class ParticleVoidFraction { cell, REV };

// Coefficients of REV: the radius has no default (a few particle diameters; the case decides).
struct REVCoeffs
{
    double radius = requiredCoefficient;     // r_REV [m]
    static const std::vector<CoefficientField<REVCoeffs>>& fields();
};

const Selector<ParticleVoidFraction>& particleVoidFractions();

} // namespace exchange
} // namespace thermalDEM
