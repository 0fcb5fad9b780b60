// The laws the coupling applies per particle and CFD step (exchange/particleHeat.hpp, the
// full pressure gradient of exchange/particleForces.hpp), against numbers worked by hand.
#include "thermalDEM/exchange/particleForces.hpp"
#include "thermalDEM/exchange/particleHeat.hpp"

#include "thermalDEM/common/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace thermalDEM;
using namespace thermalDEM::exchange;

namespace {
constexpr double pi = 3.14159265358979323846;
}

TEST(CouplingLaws, prandtlOfWater)
{
    // water near 20 C: 1000 kg/m3, 1e-6 m2/s, 4180 J/(kg K), 0.6 W/(m K): Pr = 4.18/0.6
    EXPECT_NEAR(prandtl(1000, 1e-6, 4180, 0.6), 6.966666666666667, 1e-12);  // rounding only
    EXPECT_THROW(prandtl(1000, 1e-6, 4180, 0), InputError);
}

TEST(CouplingLaws, surfaceConductanceIsHTimesSphereSurface)
{
    // h = 1000 W/(m2 K) on a 2 mm sphere: S = pi 4e-6 m2, hS = 4e-3 pi W/K
    EXPECT_NEAR(surfaceConductance(1000, 2e-3), 4e-3 * pi, 1e-17);          // rounding only
    EXPECT_THROW(surfaceConductance(1000, 0), InputError);
}

TEST(CouplingLaws, exponentialConductanceGivesTheExactLumpedGain)
{
    // hS dt/(m c) = 0.5: G = m c (1 - e^-0.5)/dt; over dt the particle gains exactly
    // m c (T_f - T0)(1 - e^-0.5), the lumped-capacitance solution
    const double hS = 0.01, mc = 0.02, dt = 1.0;
    const double G = exponentialConductance(hS, mc, dt);
    EXPECT_NEAR(G, 0.02 * 0.39346934028736658, 1e-16);                    // rounding only
    const double Tf = 350, T0 = 300;
    const double gained = convectiveHeatRate(G, Tf, T0) * dt;
    EXPECT_NEAR(gained, mc * (Tf - T0) * (1 - std::exp(-0.5)), 1e-14);
    // small steps: G -> hS (first order: hS (1 - x/2), x = 1e-6 here)
    EXPECT_NEAR(exponentialConductance(hS, mc, 2e-6) / hS, 1 - 0.5e-6, 1e-12);
    EXPECT_EQ(exponentialConductance(hS, mc, 1e-12), hS);                 // below 1e-8: hS
    EXPECT_THROW(exponentialConductance(hS, 0, dt), InputError);
}

TEST(CouplingLaws, heatRateFollowsTheTemperatureDifference)
{
    EXPECT_EQ(convectiveHeatRate(2.0, 350, 300), 100.0);    // 2 W/K times 50 K, exact
    EXPECT_EQ(convectiveHeatRate(2.0, 300, 350), -100.0);
}

TEST(CouplingLaws, fluidAtRestGivesArchimedesBuoyancy)
{
    // kinematic p without the hydrostatic head: grad p_k = 0 at rest, so grad p = rho_f g and
    // the force is -rho_f V g, the weight of the displaced water upward
    const Vec3 g{0, 0, -9.81};
    const Vec3 gradP = fullPressureGradient(1000, {0, 0, 0}, g);
    EXPECT_EQ(gradP.z, -9810.0);
    const double d = 1.5e-3, V = pi * d * d * d / 6;
    const Vec3 F = pressureGradientForce(d, gradP);
    EXPECT_NEAR(F.z, 1000 * V * 9.81, 1e-15);                               // rounding only
    EXPECT_EQ(F.x, 0.0);
    // a gradient of p_k adds rho_f grad p_k
    EXPECT_NEAR(fullPressureGradient(1000, {2, 0, 0}, g).x, 2000, 1e-12);
    EXPECT_THROW(fullPressureGradient(0, {0, 0, 0}, g), InputError);
}
