#include "thermalDEM/exchange/particleVoidFraction.hpp"

namespace thermalDEM {
namespace exchange {

const std::vector<CoefficientField<REVCoeffs>>& REVCoeffs::fields()
{
    static const std::vector<CoefficientField<REVCoeffs>> f{{"radius", &REVCoeffs::radius, "m"}};
    return f;
}

const Selector<ParticleVoidFraction>& particleVoidFractions()
{
    using S = Selector<ParticleVoidFraction>;
    static const S s = S::withCoefficients("particleVoidFraction", {
        {"cell", {ParticleVoidFraction::cell, {}}},
        {"REV", {ParticleVoidFraction::REV, describe(REVCoeffs::fields())}}});
    return s;
}

} // namespace exchange
} // namespace thermalDEM
