#include "thermalDEM/exchange/equilibrium.hpp"

#include "thermalDEM/common/error.hpp"
#include "thermalDEM/exchange/inputChecks.hpp"
#include "thermalDEM/exchange/particleForces.hpp"

#include <cmath>

namespace thermalDEM {
namespace exchange {

namespace {

void check(const char* where, const BedState& s)
{
    requirePositive(where, "diameter", s.d);
    requirePositive(where, "rhoFluid", s.rhoF);
    requirePositive(where, "muFluid", s.muF);
    requirePositive(where, "g", s.g);
    if (!(s.rhoP > s.rhoF) || !std::isfinite(s.rhoP))
    {
        throw InputError(where, "rhoParticle", str(s.rhoP), "a finite density > rhoFluid = "
                         + str(s.rhoF) + " (a particle that sinks)");
    }
}

// Net weight (rho_p - rho_f) V g [N]
double netWeight(const BedState& s)
{
    return (s.rhoP - s.rhoF) * sphereVolume(s.d) * s.g;
}

// Drag on a particle at rest in a homogeneous bed, divided by the net weight [-]
double dragRatio(const DragModel& drag, const BedState& s, double U, double eps)
{
    const double u = U / eps;  // interstitial velocity
    const DragInput in{s.d, eps, u, s.rhoF, s.muF / s.rhoF};
    return drag(in) * u / netWeight(s);
}

} // namespace

double bedBalanceResidual(const DragModel& drag, const BedState& s, double U, double eps,
                          BedBuoyancy b)
{
    check("bedBalanceResidual", s);
    requirePositive("bedBalanceResidual", "superficialVelocity", U);
    requireVoidFraction("bedBalanceResidual", eps);
    const double target = b == BedBuoyancy::PressureGradient ? eps : 1.0;
    return dragRatio(drag, s, U, eps) - target;
}

double equilibriumVoidFraction(const DragModel& drag, const BedState& s, double U,
                               BedBuoyancy b)
{
    const char* where = "equilibriumVoidFraction";
    check(where, s);
    requirePositive(where, "superficialVelocity", U);
    // The drag ratio falls with eps faster than the target for every law here (eps^(1-chi)
    // with chi > 1 against eps^0 or eps^1), so the residual is decreasing in eps: one root.
    if (bedBalanceResidual(drag, s, U, 1.0, b) >= 0.0)
    {
        throw InputError(where, "superficialVelocity", str(U),
                         "below the terminal velocity " + str(terminalVelocity(drag, s))
                         + " m/s (at or above it the bed is carried away)");
    }
    double lo = 1e-6, hi = 1.0;
    if (bedBalanceResidual(drag, s, U, lo, b) <= 0.0)
    {
        throw InputError(where, "superficialVelocity", str(U),
                         "large enough for a bed with void fraction above 1e-6");
    }
    while (hi - lo > 1e-12)
    {
        const double mid = 0.5 * (lo + hi);
        (bedBalanceResidual(drag, s, U, mid, b) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double terminalVelocity(const DragModel& drag, const BedState& s)
{
    check("terminalVelocity", s);
    // drag ratio at eps = 1 rises monotonically with U; bracket then bisect
    double lo = 0.0, hi = 1e-3;
    while (dragRatio(drag, s, hi, 1.0) < 1.0)
    {
        lo = hi;
        hi *= 2.0;
    }
    while (hi - lo > 1e-14 * hi)
    {
        const double mid = 0.5 * (lo + hi);
        (dragRatio(drag, s, mid, 1.0) < 1.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double archimedesNumber(const BedState& s)
{
    check("archimedesNumber", s);
    return s.rhoF * (s.rhoP - s.rhoF) * s.g * s.d * s.d * s.d / (s.muF * s.muF);
}

double wenYuMinimumFluidisationVelocity(const BedState& s)
{
    const double Remf = std::sqrt(33.7 * 33.7 + 0.0408 * archimedesNumber(s)) - 33.7;
    return Remf * s.muF / (s.rhoF * s.d);
}

double richardsonZakiExponent(double Ret, double dOverD)
{
    requirePositive("richardsonZakiExponent", "Ret", Ret);
    requireNonNegative("richardsonZakiExponent", "dOverD", dOverD);
    if (Ret < 0.2) return 4.65 + 19.5 * dOverD;
    if (Ret < 1.0) return (4.35 + 17.5 * dOverD) * std::pow(Ret, -0.03);
    if (Ret < 200.0) return (4.45 + 18.0 * dOverD) * std::pow(Ret, -0.1);
    if (Ret < 500.0) return 4.45 * std::pow(Ret, -0.1);
    return 2.39;
}

double richardsonZakiVoidFraction(double U, double Ut, double n, double dOverD)
{
    const char* where = "richardsonZakiVoidFraction";
    requirePositive(where, "superficialVelocity", U);
    requirePositive(where, "terminalVelocity", Ut);
    requirePositive(where, "n", n);
    requireNonNegative(where, "dOverD", dOverD);
    const double Ui = Ut * std::pow(10.0, -dOverD);
    if (U >= Ui)
    {
        throw InputError(where, "superficialVelocity", str(U), "< U_i = " + str(Ui) + " m/s");
    }
    return std::pow(U / Ui, 1.0 / n);
}

} // namespace exchange
} // namespace thermalDEM
