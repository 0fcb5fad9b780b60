#include "thermalDEM/exchange/particleHeat.hpp"

#include "thermalDEM/exchange/inputChecks.hpp"

#include <cmath>

namespace thermalDEM {
namespace exchange {

namespace {
constexpr double pi = 3.14159265358979323846;
}

double prandtl(double rhoF, double nuF, double cpF, double lambdaF)
{
    requirePositive("prandtl", "rhoFluid", rhoF);
    requirePositive("prandtl", "nuFluid", nuF);
    requirePositive("prandtl", "CpFluid", cpF);
    requirePositive("prandtl", "lambdaFluid", lambdaF);
    return rhoF * nuF * cpF / lambdaF;
}

double surfaceConductance(double h, double d)
{
    requireNonNegative("surfaceConductance", "h", h);
    requirePositive("surfaceConductance", "diameter", d);
    return h * pi * d * d;
}

double exponentialConductance(double hS, double mc, double dt)
{
    requireNonNegative("exponentialConductance", "hS", hS);
    requirePositive("exponentialConductance", "heatCapacity", mc);
    requirePositive("exponentialConductance", "dt", dt);
    const double x = hS * dt / mc;
    return x > 1e-8 ? mc * (-std::expm1(-x)) / dt : hS;
}

double convectiveHeatRate(double G, double TFluid, double T)
{
    return G * (TFluid - T);
}

} // namespace exchange
} // namespace thermalDEM
