#include "thermalDEM/exchange/convection.hpp"

#include "thermalDEM/exchange/inputChecks.hpp"
#include "thermalDEM/exchange/particleHeat.hpp"

#include <cmath>

namespace thermalDEM {
namespace exchange {

double Gunn(double Re, double Pr, double eps)
{
    requireNonNegative("Gunn", "Re", Re);
    requirePositive("Gunn", "Pr", Pr);
    requireVoidFraction("Gunn", eps);
    const double Pr3 = std::cbrt(Pr);
    return (7.0 - 10.0 * eps + 5.0 * eps * eps) * (1.0 + 0.7 * std::pow(Re, 0.2) * Pr3)
         + (1.33 - 2.4 * eps + 1.2 * eps * eps) * std::pow(Re, 0.7) * Pr3;
}

double RanzMarshall(double Re, double Pr, double eps)
{
    requireNonNegative("RanzMarshall", "Re", Re);
    requirePositive("RanzMarshall", "Pr", Pr);
    requireVoidFraction("RanzMarshall", eps);
    return 2.0 + 0.6 * std::sqrt(Re) * std::cbrt(Pr);
}

const Selector<NusseltLaw>& convectionLaws()
{
    static const Selector<NusseltLaw> laws(
        "convectionModel", {{"Gunn", &Gunn}, {"RanzMarshall", &RanzMarshall}});
    return laws;
}

NusseltLaw selectConvection(const std::string& name)
{
    return convectionLaws().select(name);
}

double heatTransferCoefficient(double Nu, double lambdaF, double d)
{
    requireNonNegative("heatTransferCoefficient", "Nu", Nu);
    requirePositive("heatTransferCoefficient", "lambdaFluid", lambdaF);
    requirePositive("heatTransferCoefficient", "diameter", d);
    return Nu * lambdaF / d;
}

double particleConductance(NusseltLaw law, const ConvectionInput& in)
{
    requirePositive("particleConductance", "diameter", in.d);
    requireNonNegative("particleConductance", "slipVelocity", in.slip);
    requirePositive("particleConductance", "nuFluid", in.nuF);
    const double Re = in.eps * in.d * in.slip / in.nuF;
    const double h = heatTransferCoefficient(law(Re, in.Pr, in.eps), in.lambdaF, in.d);
    return surfaceConductance(h, in.d);
}

} // namespace exchange
} // namespace thermalDEM
