#include "thermalDEM/exchange/wallConvection.hpp"

#include "thermalDEM/exchange/inputChecks.hpp"

#include <cmath>

namespace thermalDEM {
namespace exchange {

double wallNusselt(double ReD, double Pr, const WallNusseltCoeffs& k)
{
    requireNonNegative("wallNusselt", "ReD", ReD);
    requirePositive("wallNusselt", "Pr", Pr);
    requirePositive("wallNusselt", "a", k.a);
    requirePositive("wallNusselt", "b", k.b);
    requireNonNegative("wallNusselt", "c", k.c);
    return k.a * std::pow(ReD, k.b) * std::pow(Pr, k.c);
}

double wallHeatTransferCoefficient(double rhoF, double U, double D, double muF, double lambdaF,
                                   double Pr, const WallNusseltCoeffs& k)
{
    const char* where = "wallHeatTransferCoefficient";
    requirePositive(where, "rhoFluid", rhoF);
    requireNonNegative(where, "velocity", U);
    requirePositive(where, "columnDiameter", D);
    requirePositive(where, "muFluid", muF);
    requirePositive(where, "lambdaFluid", lambdaF);
    return wallNusselt(rhoF * U * D / muF, Pr, k) * lambdaF / D;
}

} // namespace exchange
} // namespace thermalDEM
