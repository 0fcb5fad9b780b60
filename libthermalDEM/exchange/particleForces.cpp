#include "thermalDEM/exchange/particleForces.hpp"

#include "thermalDEM/exchange/inputChecks.hpp"

namespace thermalDEM {
namespace exchange {

namespace {
constexpr double pi = 3.14159265358979323846;
}

double sphereVolume(double d)
{
    requirePositive("sphereVolume", "diameter", d);
    return pi * d * d * d / 6.0;
}

Vec3 pressureGradientForce(double d, const Vec3& gradP)
{
    const double V = sphereVolume(d);
    return {-V * gradP[0], -V * gradP[1], -V * gradP[2]};
}

Vec3 fullPressureGradient(double rhoF, const Vec3& gradpKinematic, const Vec3& g)
{
    requirePositive("fullPressureGradient", "rhoFluid", rhoF);
    return rhoF * (gradpKinematic + g);
}

double addedMass(double d, double rhoF, const AddedMass& am)
{
    requirePositive("addedMass", "diameter", d);
    requirePositive("addedMass", "rhoFluid", rhoF);
    if (!am.enabled) return 0.0;
    requireNonNegative("addedMass", "Ca", am.Ca);
    return am.Ca * rhoF * sphereVolume(d);
}

Vec3 addedMassForce(double d, double rhoF, const Vec3& DufDt, const Vec3& dupdt,
                      const AddedMass& am)
{
    const double ma = addedMass(d, rhoF, am);
    return {ma * (DufDt[0] - dupdt[0]), ma * (DufDt[1] - dupdt[1]), ma * (DufDt[2] - dupdt[2])};
}

} // namespace exchange
} // namespace thermalDEM
